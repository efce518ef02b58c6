//! An independent second method for the flexible satellite: the *nonlinear* equations of motion
//! of a lumped-mass model (platform + rotor carrier, active pendulum damper, fuel body, and the
//! two wings as particles moving with their fixed-base mode shapes), integrated by fixed-step
//! RK4 from a small nutation and fitted for the nutation growth rate and frequency, to compare
//! with Re N and Im N of the hybrid-coordinate eigen-analysis. It shares with the linear model
//! only the configuration, the resolved rotor/damper/fuel numbers of [`nutate_spacecraft::Satellite`] and the
//! continuum mode shapes φ_i(r), frequencies ω_i and modal masses m_i of `nutate-modes`; the
//! coupling coefficients (H_i, P_i, the mass block) are *not* taken from it but arise from sums
//! over particles, re-evaluated at every step in the deformed configuration.
//!
//! # Model (derived here; Kane's method about the system mass centre)
//!
//! **Bodies.** The *carrier* C: platform, the rotor (axisymmetric, spinning relative to the
//! platform at the prescribed Ω = ω_s about a3, so its inertia in platform axes is constant and
//! it adds the internal momentum h_s a3 = I_r Ω a3), the fuel mass as a point at the cavity
//! centre, a locked damper as a point; mass M_0, mass centre r_0, inertia J_0 about r_0. A
//! locked fuel body adds diag(I_ft, I_ft, I_fa) to J_0 and I_fa Ω to h_s (it spins with the
//! rotor); an active fuel body is a separate rigid body exactly as in [`crate::rigid`]
//! (quaternion C_BF, rate ω_f, friction torque τ_f, reaction −C_BF τ_f on the carrier). The
//! *damper particle* m_d at r_d = r_h + b_d u(δ), u = (sin δ2 cos δ1, −sin δ1, cos δ2 cos δ1),
//! with its exact kinematics. The *wings*: each wing (booms, blanket, tip bar) is cut into
//! `segments` strips along its length; every boom strip is two particles at the two
//! Gauss–Legendre points of the strip, every blanket strip four (two along × two across the
//! width at ±W/(2√3)), the tip bar two (at ±W/(2√3)); the lumped wing then has *exactly* the
//! continuum wing's mass, first and second moments (the rule is exact for cubics), so its rigid
//! limit is the rigid wing of `nutate_modes::ArrayConfig::rigid_properties`, and only the modal integrals (∫φ_i·φ_j dm,
//! ∫φ_i dm, ∫r×φ_i dm, which involve the transcendental shapes) carry a lumping error, O(h⁴).
//! Particle k sits at r_k = r_k⁰ + Σ_i φ_i(r_k⁰) η_i (platform axes, from the rotor mass
//! centre O), η_i the modal coordinate of mode i *of its own wing* (coordinates per wing a/b;
//! the symmetric/antisymmetric combinations of the linear model are not used here).
//!
//! **Kinematics.** All points share ω (platform rates). With S = M_0 r_0 + m_d r_d + Σ m_k r_k
//! and M the total mass, c = S/M is the system mass centre; with no external force it is
//! inertial, which fixes the velocity of O. For any point, with ρ = r − c and ρ̇ = ṙ − ċ the
//! platform-frame rates,
//!
//! ```text
//! v = ω × ρ + ρ̇,     a = ω̇ × ρ + ρ̈ + ω × (ω × ρ) + 2 ω × ρ̇.
//! ```
//!
//! Generalized speeds u = (ω, δ̇1, δ̇2, η̇_a, η̇_b); for coordinate q_j a point moves with
//! ∂ṙ/∂q̇_j = w_j (φ_j for a wing particle of that wing, b_d ∂u/∂δ_j for the damper, 0 else), so
//! its partial velocities are ∂v/∂ω = −\[ρ\]× and ∂v/∂q̇_j = w_j − P_j/M (P_j = Σ m w_j). Kane's
//! equations Σ m (∂v/∂u)·a = Q, using Σ m ρ = Σ m ρ̇ = Σ m ρ̈ = 0, give M(q) u̇ = b(q, u) with
//!
//! ```text
//! M_ωω = J(q) = J_0 + Σ m (|ρ|²𝟙 − ρ ρᵀ)     (all points, about the current mass centre)
//! M_ωj = H_j(q) = Σ m ρ × w_j                (configuration-dependent H_i)
//! M_ij = Σ m w_i·w_j − P_i·P_j / M             (lumped modal masses, not δ_ij m_i)
//! b_ω  = −ω × (J_0 ω + h_s a3) − Σ m ρ × a⁰ − C_BF τ_f
//! b_j  = Q_j − Σ m w_j · a⁰,    a⁰ = ω × (ω × ρ) + 2 ω × ρ̇ + r̈⁰ − c̈⁰
//! ```
//!
//! (a⁰ the velocity-dependent acceleration; r̈⁰ = b_d Σ_kl ∂²u/∂δ_k∂δ_l δ̇_k δ̇_l for the damper,
//! 0 else; c̈⁰ = m_d r̈⁰_d/M). Generalized forces Q_δ = −k_d δ − c_d b_d² δ̇ (Eq. 9, as in the rigid
//! model) and Q_η = −k_i η_i − 2 ζ ω_i m_i η̇_i with the *continuum* m_i and k_i = m_i ω_i².
//! M is assembled from the particle sums at every evaluation and solved by Cholesky
//! ([`SimError::SingularMass`] if it is not positive definite). Nothing is linearized:
//! ω × (ω × ρ), 2ω × ρ̇, J(η, δ), H(η, δ) and the mass-centre shift c(η, δ) are all kept.
//!
//! **Invariants** (tested): the angular momentum about the mass centre
//! H = J_0 ω + h_s a3 + Σ m ρ × v (+ C_BF J_f ω_f) is constant in inertial space, so |H| is
//! conserved; with the rotor's relative rate prescribed the Jacobi integral
//! E = ½ ωᵀJ_0ω + ½ Σ m |v|² + ½ Σ k_i η_i² + ½ k_d |δ|² (+ ½ ω_fᵀJ_fω_f) is conserved when
//! every damping is zero (the motor's work I_r Ω ω̇3 is exactly the h_s·ω part of the kinetic
//! energy, which E leaves out).
//!
//! **Reading the result.** [`LumpedModel::linear_start`] starts on the real part of the linear
//! nutation eigenvector (α̇ → ω, δ, and the symmetric/antisymmetric η_s, η_n → per-wing
//! η_a = (η_s + η_n)/√2, η_b = s_c (η_s − η_n)/√2 of [`nutate_spacecraft::wing`]; an active fuel
//! body's tilt ξ to its attitude and rate). [`fit_nutation`] fits the carrier rates ω1, ω2 by the two-term linear
//! prediction s_{n+1} = 2 e^{σΔ} cos(ω_NΔ) s_n − e^{2σΔ} s_{n−1}, exact for one damped
//! oscillation, so the elliptical polarisation of the mode leaves no ripple in the estimate.
//!
//! ```
//! use nutate_sim::lumped::{LumpedModel, SimulationOptions};
//! use nutate_spacecraft::Spacecraft;
//! let mut desc = Spacecraft::default();
//! desc.satellite.flexible.enabled = true; // low-frequency array, (1,1,1) modes
//! desc.satellite.flexible.damping_ratio = 0.002;
//! let model = LumpedModel::new(&desc, 2).unwrap();
//! let start = model.linear_start(&desc, 1e-4).unwrap();
//! let opts = SimulationOptions { step: 0.02, duration: 20.0, settle: 0.0, sample_interval: 0.2 };
//! let sim = model.simulate(&start.state, &opts, |_| {}).unwrap();
//! // Over 20 s the fitted frequency is within a few per mille of Im N.
//! assert!((sim.fit.frequency / start.frequency - 1.0).abs() < 5e-3);
//! ```

use crate::error::{SimError, invalid};
use crate::pendulum::{PendulumDirections, fuel_friction};
use nalgebra::{DMatrix, DVector, Matrix3, Quaternion, UnitQuaternion, Vector3};
use nutate_core::ode::{OdeState, OdeSystem};
use nutate_modes::ModeClass;
use serde::Serialize;

mod build;
mod run;
pub(crate) use run::nearest_eigenvalue;
pub use run::{
    LinearStart, MAX_STEPS, NutationFit, Sample, Simulation, SimulationOptions, fit_nutation,
    fit_oscillation,
};

/// Half-spacing of the two Gauss–Legendre points of a unit interval, 1/(2√3).
const GAUSS: f64 = 0.288_675_134_594_812_9;

/// One wing mode as a coordinate of the lumped model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WingMode {
    /// Coordinate name, e.g. `eps1_a` (wing a, first bending mode), `mu2_b`.
    pub name: String,
    /// Wing: 0 = a (on +a1), 1 = b (on −a1).
    pub wing: usize,
    /// Mode class.
    pub class: ModeClass,
    /// 1-based index within the class.
    pub index: usize,
    /// Fixed-base natural frequency ω_i [rad/s].
    pub frequency: f64,
    /// Continuum modal mass m_i \[kg\] (1 for the mass-normalised shapes, up to quadrature).
    pub modal_mass: f64,
    /// Modal stiffness k_i = m_i ω_i² [N/m].
    pub stiffness: f64,
    /// Modal damping coefficient 2 ζ_i ω_i m_i [N·s/m] (ζ_i of
    /// [`nutate_spacecraft::FlexibleConfig::mode_damping_ratio`]).
    pub damping: f64,
}

/// A wing particle: mass, undeformed position and the mode shapes of its wing at that point.
#[derive(Debug, Clone, PartialEq)]
struct Particle {
    mass: f64,
    /// Undeformed position from the rotor mass centre, platform axes \[m\].
    position: Vector3<f64>,
    /// Wing 0 or 1.
    wing: usize,
    /// φ_i at the particle for the modes of its wing, platform axes (dimensionless).
    shapes: Vec<Vector3<f64>>,
}

/// The active pendulum damper.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Pendulum {
    mass: f64,
    hinge: Vector3<f64>,
    arm: f64,
    stiffness: f64,
    damping: f64,
}

/// The active fuel body: inertia diag and friction coefficients diag(I_s1, I_s1, I_s3) c_f.
#[derive(Debug, Clone, Copy, PartialEq)]
struct FuelBody {
    inertia: Vector3<f64>,
    friction: Vector3<f64>,
}

/// The lumped-mass nonlinear model of the (rigid or flexible) satellite.
#[derive(Debug, Clone, PartialEq)]
pub struct LumpedModel {
    carrier_mass: f64,
    carrier_centre: Vector3<f64>,
    carrier_inertia: Matrix3<f64>,
    spin_momentum: f64,
    spin_rate: f64,
    total_mass: f64,
    damper: Option<Pendulum>,
    fuel: Option<FuelBody>,
    particles: Vec<Particle>,
    modes: Vec<WingMode>,
    per_wing: usize,
    /// Σ m w_i·w_j over the wing particles (constant) \[kg\].
    gram: DMatrix<f64>,
    /// Σ m w_i over the wing particles (constant) \[kg\].
    momentum: Vec<Vector3<f64>>,
    nutation_frequency: f64,
}

/// The integration state.
#[derive(Debug, Clone, PartialEq)]
pub struct LumpedState {
    /// Carrier (platform) angular velocity, platform axes [rad/s].
    pub omega: Vector3<f64>,
    /// Damper angles δ1, δ2 \[rad\] and rates [rad/s] (zero without an active damper).
    pub delta: [f64; 4],
    /// Modal coordinates η, wing a's modes then wing b's \[m\].
    pub eta: DVector<f64>,
    /// Modal rates η̇ [m/s].
    pub eta_rate: DVector<f64>,
    /// Fuel attitude relative to the carrier, quaternion (w, x, y, z).
    pub fuel_attitude: Quaternion<f64>,
    /// Fuel inertial angular velocity in fuel axes [rad/s].
    pub fuel_rate: Vector3<f64>,
}

impl LumpedState {
    /// Whether every component of the state is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.omega
            .iter()
            .chain(&self.delta)
            .chain(self.eta.iter())
            .chain(self.eta_rate.iter())
            .chain(self.fuel_attitude.coords.iter())
            .chain(self.fuel_rate.iter())
            .all(|x| x.is_finite())
    }
}

impl LumpedModel {
    /// The modal coordinates, wing a's modes then wing b's.
    #[must_use]
    pub fn modes(&self) -> &[WingMode] {
        &self.modes
    }

    /// Number of wing particles.
    #[must_use]
    pub fn particle_count(&self) -> usize {
        self.particles.len()
    }

    /// Total mass \[kg\].
    #[must_use]
    pub fn total_mass(&self) -> f64 {
        self.total_mass
    }

    /// The lumped modal mass matrix Σ m φ_i·φ_j over the wing particles \[kg\] (the continuum
    /// value is diag(m_i); the difference is the lumping error).
    #[must_use]
    pub fn lumped_modal_mass(&self) -> &DMatrix<f64> {
        &self.gram
    }

    /// The lumped momentum coefficients Σ m φ_i over the wing particles, platform axes \[kg\].
    #[must_use]
    pub fn lumped_momentum(&self) -> &[Vector3<f64>] {
        &self.momentum
    }

    /// The nominal state perturbed by a carrier rate `omega` [rad/s].
    #[must_use]
    pub fn nominal(&self, omega: Vector3<f64>) -> LumpedState {
        let n = self.modes.len();
        LumpedState {
            omega,
            delta: [0.0; 4],
            eta: DVector::zeros(n),
            eta_rate: DVector::zeros(n),
            fuel_attitude: Quaternion::identity(),
            fuel_rate: Vector3::new(0.0, 0.0, self.spin_rate),
        }
    }

    fn check_state(&self, s: &LumpedState) -> Result<(), SimError> {
        let n = self.modes.len();
        if s.eta.len() != n || s.eta_rate.len() != n {
            return Err(invalid(
                "state modal coordinates",
                s.eta.len() as f64,
                "one per mode",
            ));
        }
        if s.is_finite() {
            Ok(())
        } else {
            Err(SimError::NonFiniteState)
        }
    }

    /// Every moving point with its kinematics for a state.
    fn kinematics(&self, s: &LumpedState) -> Kinematics<'_> {
        let mut points = Vec::with_capacity(self.particles.len() + 2);
        points.push(Point {
            mass: self.carrier_mass,
            r: self.carrier_centre,
            rd: Vector3::zeros(),
            rdd0: Vector3::zeros(),
            partials: Partials::None,
        });
        let nd = if self.damper.is_some() { 2 } else { 0 };
        if let Some(d) = &self.damper {
            let dir = PendulumDirections::new(s.delta[0], s.delta[1]);
            let (r1, r2) = (s.delta[2], s.delta[3]);
            points.push(Point {
                mass: d.mass,
                r: d.hinge + dir.u * d.arm,
                rd: dir.velocity(r1, r2) * d.arm,
                rdd0: dir.centripetal(r1, r2) * d.arm,
                partials: Partials::Damper([(3, dir.u1 * d.arm), (4, dir.u2 * d.arm)]),
            });
        }
        let (eta, eta_rate) = (s.eta.as_slice(), s.eta_rate.as_slice());
        for p in &self.particles {
            let off = p.wing * self.per_wing;
            // Σ φ_i η_i and Σ φ_i η̇_i component by component in scalars (the roundings of the
            // Vector3 sums from zero, in the same order; the accumulators stay in registers).
            let (mut d, mut dd) = ([0.0_f64; 3], [0.0_f64; 3]);
            let coords = eta[off..].iter().zip(&eta_rate[off..]);
            for (phi, (&e, &er)) in p.shapes.iter().zip(coords) {
                for c in 0..3 {
                    d[c] += phi[c] * e;
                    dd[c] += phi[c] * er;
                }
            }
            points.push(Point {
                mass: p.mass,
                r: p.position + Vector3::from(d),
                rd: Vector3::from(dd),
                rdd0: Vector3::zeros(),
                partials: Partials::Wing {
                    first: 3 + nd + off,
                    shapes: &p.shapes,
                },
            });
        }
        let m = self.total_mass;
        let (mut first, mut first_rate, mut first_acc) =
            (Vector3::zeros(), Vector3::zeros(), Vector3::zeros());
        for p in &points {
            first += p.r * p.mass;
            first_rate += p.rd * p.mass;
            first_acc += p.rdd0 * p.mass;
        }
        Kinematics {
            points,
            centre: first / m,
            centre_rate: first_rate / m,
            centre_acc0: first_acc / m,
            damper_coordinates: nd,
        }
    }

    /// Time derivative of the state (the module's equations).
    ///
    /// # Errors
    /// [`SimError::InvalidParameter`] for a non-finite or mis-sized state;
    /// [`SimError::SingularMass`] if the assembled mass matrix is not positive definite.
    pub fn derivative(&self, s: &LumpedState) -> Result<LumpedState, SimError> {
        self.check_state(s)?;
        let w = s.omega;
        let k = self.kinematics(s);
        let nd = k.damper_coordinates;
        let ne = self.modes.len();
        let nu = 3 + nd + ne;
        let mut mass = DMatrix::zeros(nu, nu);
        let mut rhs = DVector::zeros(nu);
        // Fuel friction torque on the fuel body (fuel axes) and the reaction on the carrier.
        let c_bf = UnitQuaternion::new_unchecked(s.fuel_attitude)
            .to_rotation_matrix()
            .into_inner();
        let (reaction, fuel_rate) = match &self.fuel {
            Some(f) => {
                let (tau, rate) = fuel_friction(
                    &f.inertia,
                    &f.friction,
                    self.spin_rate,
                    &w,
                    &s.fuel_rate,
                    &c_bf,
                );
                (-tau, rate)
            }
            None => (Vector3::zeros(), Vector3::zeros()),
        };
        let mut j = self.carrier_inertia;
        let mut b_w = reaction
            - w.cross(&(self.carrier_inertia * w + Vector3::new(0.0, 0.0, self.spin_momentum)));
        // H_q = Σ m ρ × w_q, accumulated per generalized speed and written to both
        // off-diagonal blocks at the end (each entry the same sum in the same order as
        // adding every point's term to the matrix directly).
        let mut coupling = vec![[0.0_f64; 3]; nu];
        {
            let rhs = rhs.as_mut_slice();
            for p in &k.points {
                let m = p.mass;
                let rho = p.r - k.centre;
                let rho_d = p.rd - k.centre_rate;
                let a0 = w.cross(&w.cross(&rho)) + w.cross(&rho_d) * 2.0 + p.rdd0 - k.centre_acc0;
                // J += (𝟙|ρ|² − ρρᵀ) m entry by entry, the upper triangle mirrored: the same
                // products and differences as the matrix expression (ρ_r ρ_c = ρ_c ρ_r).
                let n2 = rho.norm_squared();
                for r in 0..3 {
                    for c in r..3 {
                        let d = if r == c { n2 } else { 0.0 };
                        let t = (d - rho[r] * rho[c]) * m;
                        j[(r, c)] += t;
                        if c != r {
                            j[(c, r)] += t;
                        }
                    }
                }
                b_w -= rho.cross(&a0) * m;
                let mut couple = |q: usize, wq: &Vector3<f64>| {
                    let h = rho.cross(wq) * m;
                    let cq = &mut coupling[q];
                    for r in 0..3 {
                        cq[r] += h[r];
                    }
                    rhs[q] -= m * wq.dot(&a0);
                };
                match &p.partials {
                    Partials::None => {}
                    Partials::Damper(d) => {
                        for (q, wq) in d {
                            couple(*q, wq);
                        }
                    }
                    Partials::Wing { first, shapes } => {
                        for (i, wq) in shapes.iter().enumerate() {
                            couple(first + i, wq);
                        }
                    }
                }
            }
        }
        for (q, cq) in coupling.iter().enumerate().skip(3) {
            for r in 0..3 {
                mass[(r, q)] = cq[r];
                mass[(q, r)] = cq[r];
            }
        }
        for r in 0..3 {
            rhs[r] = b_w[r];
            for c in 0..3 {
                mass[(r, c)] = j[(r, c)];
            }
        }
        // The q–q block: Σ m w_i·w_j − P_i·P_j/M (wing Gram matrix precomputed).
        let mut momentum = Vec::with_capacity(nd + ne);
        if let (Some(d), Some(p)) = (&self.damper, k.points.get(1)) {
            for (qa, wa) in p.partials.iter() {
                for (qb, wb) in p.partials.iter() {
                    mass[(qa, qb)] += d.mass * wa.dot(&wb);
                }
                momentum.push(wa * d.mass);
            }
        }
        momentum.extend(self.momentum.iter().copied());
        for a in 0..ne {
            for b in 0..ne {
                mass[(3 + nd + a, 3 + nd + b)] += self.gram[(a, b)];
            }
        }
        for (a, pa) in momentum.iter().enumerate() {
            for (b, pb) in momentum.iter().enumerate() {
                mass[(3 + a, 3 + b)] -= pa.dot(pb) / self.total_mass;
            }
        }
        if let Some(d) = &self.damper {
            for i in 0..2 {
                rhs[3 + i] -= d.stiffness * s.delta[i] + d.damping * d.arm * d.arm * s.delta[2 + i];
            }
        }
        for (i, m) in self.modes.iter().enumerate() {
            rhs[3 + nd + i] -= m.stiffness * s.eta[i] + m.damping * s.eta_rate[i];
        }
        let acc = match mass.clone().cholesky() {
            Some(ch) => ch.solve(&rhs),
            None => {
                return Err(SimError::SingularMass {
                    min_eigenvalue: mass.symmetric_eigen().eigenvalues.min(),
                });
            }
        };
        let wf = Quaternion::new(0.0, s.fuel_rate.x, s.fuel_rate.y, s.fuel_rate.z);
        let wb = Quaternion::new(0.0, w.x, w.y, w.z);
        let delta = if nd == 2 {
            [s.delta[2], s.delta[3], acc[3], acc[4]]
        } else {
            [0.0; 4]
        };
        Ok(LumpedState {
            omega: Vector3::new(acc[0], acc[1], acc[2]),
            delta,
            eta: s.eta_rate.clone(),
            eta_rate: acc.rows(3 + nd, ne).into_owned(),
            fuel_attitude: (s.fuel_attitude * wf - wb * s.fuel_attitude) * 0.5,
            fuel_rate,
        })
    }

    /// System angular momentum about the mass centre, platform axes [N·m·s], summed directly
    /// from the point velocities (not from the mass matrix).
    ///
    /// # Errors
    /// As [`Self::derivative`] for a bad state.
    pub fn angular_momentum(&self, s: &LumpedState) -> Result<Vector3<f64>, SimError> {
        self.check_state(s)?;
        let k = self.kinematics(s);
        let mut h = self.carrier_inertia * s.omega + Vector3::new(0.0, 0.0, self.spin_momentum);
        for p in &k.points {
            let rho = p.r - k.centre;
            let v = s.omega.cross(&rho) + p.rd - k.centre_rate;
            h += rho.cross(&v) * p.mass;
        }
        if let Some(f) = &self.fuel {
            let c_bf = UnitQuaternion::new_unchecked(s.fuel_attitude).to_rotation_matrix();
            h += c_bf * f.inertia.component_mul(&s.fuel_rate);
        }
        Ok(h)
    }

    /// The Jacobi integral E \[J\] of the module docs (conserved when undamped), from the point
    /// velocities.
    ///
    /// # Errors
    /// As [`Self::derivative`] for a bad state.
    pub fn energy(&self, s: &LumpedState) -> Result<f64, SimError> {
        self.check_state(s)?;
        let k = self.kinematics(s);
        let mut e = 0.5 * s.omega.dot(&(self.carrier_inertia * s.omega));
        for p in &k.points {
            let v = s.omega.cross(&(p.r - k.centre)) + p.rd - k.centre_rate;
            e += 0.5 * p.mass * v.norm_squared();
        }
        for (i, m) in self.modes.iter().enumerate() {
            e += 0.5 * m.stiffness * s.eta[i] * s.eta[i];
        }
        if let Some(d) = &self.damper {
            e += 0.5 * d.stiffness * (s.delta[0] * s.delta[0] + s.delta[1] * s.delta[1]);
        }
        if let Some(f) = &self.fuel {
            e += 0.5 * s.fuel_rate.dot(&f.inertia.component_mul(&s.fuel_rate));
        }
        Ok(e)
    }

    /// One classical RK4 step of length `h` (s) (fuel quaternion renormalized).
    ///
    /// # Errors
    /// As [`Self::derivative`].
    pub fn rk4_step(&self, s: &LumpedState, h: f64) -> Result<LumpedState, SimError> {
        nutate_core::ode::rk4_step(self, 0.0, s, h)
    }

    /// Eq. 3's nutation frequency of the resolved satellite [rad/s] (to choose steps).
    #[must_use]
    pub fn eq3_nutation_frequency(&self) -> f64 {
        self.nutation_frequency
    }
}

/// The partial velocities ∂ṙ/∂q̇ of a point, each with its generalized-speed index: borrowed
/// from the particle's mode shapes for a wing point, so that a derivative evaluation does not
/// allocate per particle.
enum Partials<'a> {
    /// A point of the carrier (moves with ω only).
    None,
    /// The damper mass: its two pendulum angles.
    Damper([(usize, Vector3<f64>); 2]),
    /// A wing particle: modal coordinates `first..first + shapes.len()`.
    Wing {
        first: usize,
        shapes: &'a [Vector3<f64>],
    },
}

impl Partials<'_> {
    /// (generalized-speed index, ∂ṙ/∂q̇) pairs.
    fn iter(&self) -> impl Iterator<Item = (usize, Vector3<f64>)> + '_ {
        let (damper, wing): (&[(usize, Vector3<f64>)], _) = match self {
            Partials::None => (&[], None),
            Partials::Damper(d) => (d, None),
            Partials::Wing { first, shapes } => (&[], Some((*first, *shapes))),
        };
        let wing = wing.into_iter().flat_map(|(first, shapes)| {
            shapes
                .iter()
                .enumerate()
                .map(move |(i, phi)| (first + i, *phi))
        });
        damper.iter().copied().chain(wing)
    }
}

/// A point of the system with its kinematics (platform axes, from the rotor mass centre).
struct Point<'a> {
    mass: f64,
    r: Vector3<f64>,
    rd: Vector3<f64>,
    /// Velocity-dependent part of r̈ (damper only).
    rdd0: Vector3<f64>,
    /// (generalized-speed index, ∂ṙ/∂q̇).
    partials: Partials<'a>,
}

struct Kinematics<'a> {
    points: Vec<Point<'a>>,
    centre: Vector3<f64>,
    centre_rate: Vector3<f64>,
    centre_acc0: Vector3<f64>,
    damper_coordinates: usize,
}

impl OdeState for LumpedState {
    fn add_scaled(&mut self, h: f64, d: &Self) {
        for (x, dx) in self.delta.iter_mut().zip(&d.delta) {
            *x += h * dx;
        }
        self.omega += d.omega * h;
        self.eta += &d.eta * h;
        self.eta_rate += &d.eta_rate * h;
        self.fuel_attitude += d.fuel_attitude * h;
        self.fuel_rate += d.fuel_rate * h;
    }
    fn scale(&mut self, a: f64) {
        for x in &mut self.delta {
            *x *= a;
        }
        self.omega *= a;
        self.eta *= a;
        self.eta_rate *= a;
        self.fuel_attitude *= a;
        self.fuel_rate *= a;
    }
    fn is_finite(&self) -> bool {
        LumpedState::is_finite(self)
    }
}

impl OdeSystem for LumpedModel {
    type State = LumpedState;
    type Error = SimError;
    fn derivative(&self, _t: f64, s: &LumpedState) -> Result<LumpedState, SimError> {
        LumpedModel::derivative(self, s)
    }
    /// The fuel attitude quaternion renormalized after each step.
    fn project(&self, s: &mut LumpedState) {
        s.fuel_attitude = s.fuel_attitude.normalize();
    }
}

//! A second method for the whole chain: the *nonlinear* equations of motion of the rigid
//! dual-spin satellite, written independently of the linearizer (Newton–Euler for the carrier
//! and the fuel body, Lagrange for the pendulum with the two-body reduced mass), integrated by
//! fixed-step RK4 from a small nutation; the decay (or growth) rate of the nutation envelope is
//! then fitted and compared with Re N of the eigen-analysis.
//!
//! Bodies: the *carrier* (platform, arrays, rotor as a body of fixed relative spin Ω_r = ω_s
//! held by the despin motor, fuel as a point mass) with inertia J_c about its own mass centre;
//! the damper particle m_d at p = r_h + b_d u(δ) from the carrier's mass centre
//! (u = (sin δ2 cos δ1, −sin δ1, cos δ2 cos δ1), the (0, δ2, δ1) sequence), reduced mass
//! μ = M_c m_d/(M_c + m_d); the fuel body (inertia diag(I_ft, I_ft, I_fa) in its own axes),
//! attitude C_BF relative to the carrier by a quaternion, angular velocity ω_f in fuel axes.
//!
//! ```text
//! H = J_c ω + h_r a3 + μ p × v,   v = ṗ + ω × p            (about the system mass centre)
//! Ḣ + ω × H = −τ_f                                        (carrier + particle)
//! J_f ω̇_f + ω_f × J_f ω_f = τ_f,  τ_f = −c_f diag(I_s1, I_s1, I_s3)(ω_f − C_BFᵀ(ω + Ω_r a3))
//! μ b_d [u_k · v̇ − v · (ω × u_k)] = −k_d δ_k − c_d b_d² δ̇_k,  u_k = ∂u/∂δ_k
//! ```

use crate::config::BodyMode;
use crate::error::StabilityError;
use crate::satellite::Satellite;
use nalgebra::{Matrix3, Quaternion, SMatrix, SVector, UnitQuaternion, Vector3};

/// The integration state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// Carrier angular velocity in carrier (platform) axes [rad/s].
    pub omega: Vector3<f64>,
    /// Damper angles \[rad\] and rates [rad/s].
    pub delta: [f64; 4],
    /// Fuel attitude relative to the carrier, quaternion (w, x, y, z).
    pub fuel_attitude: Quaternion<f64>,
    /// Fuel inertial angular velocity in fuel axes [rad/s].
    pub fuel_rate: Vector3<f64>,
}

/// The nonlinear model's constant parameters, from a resolved satellite.
#[derive(Debug, Clone, PartialEq)]
pub struct NonlinearModel {
    j_c: Matrix3<f64>,
    h_r: f64,
    spin_rate: f64,
    damper: Option<(f64, f64, Vector3<f64>, f64, f64)>,
    fuel: Option<(Vector3<f64>, Vector3<f64>)>,
}

/// The damper arm direction u(δ) = (sin δ2 cos δ1, −sin δ1, cos δ2 cos δ1) (the (0, δ2, δ1)
/// sequence) and its first and second partial derivatives, shared by the rigid and the
/// lumped flexible nonlinear models.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PendulumDirections {
    /// u.
    pub u: Vector3<f64>,
    /// ∂u/∂δ1.
    pub u1: Vector3<f64>,
    /// ∂u/∂δ2.
    pub u2: Vector3<f64>,
    /// ∂²u/∂δ1².
    pub u11: Vector3<f64>,
    /// ∂²u/∂δ1∂δ2.
    pub u12: Vector3<f64>,
    /// ∂²u/∂δ2².
    pub u22: Vector3<f64>,
}

impl PendulumDirections {
    /// At the angles δ1, δ2 \[rad\].
    pub fn new(delta1: f64, delta2: f64) -> Self {
        let (s1, c1) = delta1.sin_cos();
        let (s2, c2) = delta2.sin_cos();
        Self {
            u: Vector3::new(s2 * c1, -s1, c2 * c1),
            u1: Vector3::new(-s2 * s1, -c1, -c2 * s1),
            u2: Vector3::new(c2 * c1, 0.0, -s2 * c1),
            u11: Vector3::new(-s2 * c1, s1, -c2 * c1),
            u12: Vector3::new(-c2 * s1, 0.0, s2 * s1),
            u22: Vector3::new(-s2 * c1, 0.0, -c2 * c1),
        }
    }

    /// u̇ for the rates δ̇1, δ̇2 \[rad/s\].
    pub fn velocity(&self, rate1: f64, rate2: f64) -> Vector3<f64> {
        self.u1 * rate1 + self.u2 * rate2
    }

    /// The rate-squared part of ü (ü with δ̈ = 0) [1/s²].
    pub fn centripetal(&self, rate1: f64, rate2: f64) -> Vector3<f64> {
        self.u11 * (rate1 * rate1) + self.u12 * (2.0 * rate1 * rate2) + self.u22 * (rate2 * rate2)
    }
}

/// The boundary-layer friction torque τ = −c_f diag(I_s1, I_s1, I_s3)(ω_f − C_BFᵀ(ω + Ω_r a3))
/// on a fuel body of principal inertia `inertia` (fuel axes) and friction coefficients
/// `friction` = c_f diag(I_s1, I_s1, I_s3): the torque in carrier axes (C_BF τ) and the fuel
/// body's angular acceleration in fuel axes (Euler's equations). Shared by the rigid and the
/// lumped flexible nonlinear models.
pub(crate) fn fuel_friction(
    inertia: &Vector3<f64>,
    friction: &Vector3<f64>,
    spin_rate: f64,
    omega: &Vector3<f64>,
    fuel_rate: &Vector3<f64>,
    c_bf: &Matrix3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    let wr = omega + Vector3::new(0.0, 0.0, spin_rate);
    let tau = -friction.component_mul(&(fuel_rate - c_bf.transpose() * wr));
    let gyro = fuel_rate.cross(&inertia.component_mul(fuel_rate));
    (c_bf * tau, (tau - gyro).component_div(inertia))
}

fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

impl NonlinearModel {
    /// Builds the model from a resolved satellite (independently of the linear model: only the
    /// mass properties are shared).
    ///
    /// # Errors
    /// [`StabilityError::NotDecoupled`] is not raised here; a non-finite inertia gives
    /// [`StabilityError::InvalidParameter`].
    pub fn new(sat: &Satellite) -> Result<Self, StabilityError> {
        // sat.carrier_inertia is about the *system* mass centre with the particle at its
        // nominal place; remove the particle to get the carrier about its own mass centre.
        let cm = Vector3::from(sat.mass_centre);
        let mut j_c = sat.carrier_inertia;
        let mut damper = None;
        if let Some(d) = sat.damper.as_ref().filter(|d| d.mode == BodyMode::Active) {
            let m = sat.total_mass;
            let mc = m - d.mass;
            // Particle at height L1 above the system cm; carrier cm at −m_d L1/M_c.
            let l1 = d.particle_lever;
            let dp = Vector3::new(0.0, 0.0, l1);
            j_c -= crate::mass::parallel_axis(d.mass, &dp);
            let dc = Vector3::new(0.0, 0.0, -d.mass * l1 / mc);
            j_c -= crate::mass::parallel_axis(mc, &dc);
            let mu = mc * d.mass / m;
            let hinge = Vector3::new(0.0, 0.0, d.hinge_lever) - dc;
            damper = Some((mu, d.arm_length, hinge, d.stiffness, d.damping_coefficient));
        }
        let _ = cm;
        let fuel = sat
            .fuel
            .as_ref()
            .filter(|f| f.mode == BodyMode::Active)
            .map(|f| {
                let (is1, is3) = f.wetted_moments;
                (
                    Vector3::new(f.transverse_inertia, f.transverse_inertia, f.axial_inertia),
                    Vector3::new(is1, is1, is3) * f.skin_friction,
                )
            });
        let mut h_r = sat.rotor_momentum();
        if let Some(f) = sat.fuel.as_ref().filter(|f| f.mode == BodyMode::Locked) {
            // A locked fuel body spins with the rotor and tilts with the carrier.
            // Its axial inertia joins the carrier's (it turns with ω3 as well as with the
            // rotor's relative spin).
            j_c += Matrix3::from_diagonal(&Vector3::new(
                f.transverse_inertia,
                f.transverse_inertia,
                f.axial_inertia,
            ));
            h_r += f.axial_inertia * sat.spin_rate;
        }
        if j_c.iter().any(|x| !x.is_finite()) {
            return Err(crate::error::invalid(
                "carrier inertia",
                f64::NAN,
                "must be finite",
            ));
        }
        // The carrier inertia positive definite makes every mass matrix of `derivative`
        // (J_c, or J_c plus the particle's positive semi-definite terms) invertible, so the
        // solves there cannot fail.
        if j_c.cholesky().is_none() {
            return Err(crate::error::invalid(
                "carrier inertia (smallest diagonal entry)",
                j_c.diagonal().min(),
                "must be positive definite",
            ));
        }
        Ok(Self {
            j_c,
            h_r,
            spin_rate: sat.spin_rate,
            damper,
            fuel,
        })
    }

    /// The nominal state perturbed by a transverse carrier rate `omega1` [rad/s] about a1.
    #[must_use]
    pub fn initial(&self, omega1: f64) -> State {
        State {
            omega: Vector3::new(omega1, 0.0, 0.0),
            delta: [0.0; 4],
            fuel_attitude: Quaternion::identity(),
            fuel_rate: Vector3::new(0.0, 0.0, self.spin_rate),
        }
    }

    /// Time derivative of the state.
    #[must_use]
    pub fn derivative(&self, s: &State) -> State {
        let w = s.omega;
        let q = UnitQuaternion::new_unchecked(s.fuel_attitude);
        let c_bf = q.to_rotation_matrix().into_inner();
        // Fuel friction torque on the fuel body, in fuel and carrier axes.
        let (tau_f, fuel_dot) = match &self.fuel {
            Some((jf, d)) => fuel_friction(jf, d, self.spin_rate, &w, &s.fuel_rate, &c_bf),
            None => (Vector3::zeros(), Vector3::zeros()),
        };
        let hr = Vector3::new(0.0, 0.0, self.h_r);
        let (omega_dot, delta_dot) = match &self.damper {
            None => {
                let h = self.j_c * w + hr;
                let rhs = -tau_f - w.cross(&h);
                // Invertible: J_c was checked positive definite in `new`.
                let wd = self.j_c.lu().solve(&rhs).unwrap_or_else(Vector3::zeros);
                (wd, [0.0; 4])
            }
            Some((mu, bd, hinge, k, c)) => {
                let (d1, d2, r1, r2) = (s.delta[0], s.delta[1], s.delta[2], s.delta[3]);
                let dir = PendulumDirections::new(d1, d2);
                let (u1, u2) = (dir.u1, dir.u2);
                let p = hinge + dir.u * *bd;
                let pd = dir.velocity(r1, r2) * *bd;
                let v = pd + w.cross(&p);
                let a0 = dir.centripetal(r1, r2) * *bd + w.cross(&pd);
                let h = self.j_c * w + hr + p.cross(&v) * *mu;
                let px = skew(&p);
                let mut a = SMatrix::<f64, 5, 5>::zeros();
                let mut b = SVector::<f64, 5>::zeros();
                let a11 = self.j_c - px * px * *mu;
                let uk = [u1, u2];
                for i in 0..3 {
                    for j in 0..3 {
                        a[(i, j)] = a11[(i, j)];
                    }
                }
                for (kk, ukk) in uk.iter().enumerate() {
                    let col = px * ukk * (*mu * *bd);
                    for i in 0..3 {
                        a[(i, 3 + kk)] = col[i];
                        a[(3 + kk, i)] = col[i];
                    }
                    for (ll, ull) in uk.iter().enumerate() {
                        a[(3 + kk, 3 + ll)] = *mu * *bd * *bd * ukk.dot(ull);
                    }
                }
                // Row k of the particle equations: −μ b_d u_kᵀ[p]× ω̇ = +(μ b_d [p]× u_k)ᵀ ω̇.
                let rhs1 = -tau_f - w.cross(&h) - pd.cross(&v) * *mu - p.cross(&a0) * *mu;
                for i in 0..3 {
                    b[i] = rhs1[i];
                }
                let rates = [r1, r2];
                let angles = [d1, d2];
                for kk in 0..2 {
                    let q_k = -k * angles[kk] - c * bd * bd * rates[kk];
                    b[3 + kk] =
                        q_k + *mu * *bd * v.dot(&w.cross(&uk[kk])) - *mu * *bd * uk[kk].dot(&a0);
                }
                // Positive definite (kinetic energy), J_c checked in `new`.
                let x = a.lu().solve(&b).unwrap_or_else(SVector::zeros);
                (Vector3::new(x[0], x[1], x[2]), [r1, r2, x[3], x[4]])
            }
        };
        let wf = Quaternion::new(0.0, s.fuel_rate.x, s.fuel_rate.y, s.fuel_rate.z);
        let wb = Quaternion::new(0.0, w.x, w.y, w.z);
        let qd = (s.fuel_attitude * wf - wb * s.fuel_attitude) * 0.5;
        State {
            omega: omega_dot,
            delta: delta_dot,
            fuel_attitude: qd,
            fuel_rate: fuel_dot,
        }
    }
}

fn axpy(s: &State, h: f64, d: &State) -> State {
    State {
        omega: s.omega + d.omega * h,
        delta: [
            s.delta[0] + h * d.delta[0],
            s.delta[1] + h * d.delta[1],
            s.delta[2] + h * d.delta[2],
            s.delta[3] + h * d.delta[3],
        ],
        fuel_attitude: s.fuel_attitude + d.fuel_attitude * h,
        fuel_rate: s.fuel_rate + d.fuel_rate * h,
    }
}

/// One classical RK4 step of length `h` \[s\] (the quaternion renormalized after the step).
#[must_use]
pub fn rk4_step(m: &NonlinearModel, s: &State, h: f64) -> State {
    let k1 = m.derivative(s);
    let k2 = m.derivative(&axpy(s, 0.5 * h, &k1));
    let k3 = m.derivative(&axpy(s, 0.5 * h, &k2));
    let k4 = m.derivative(&axpy(s, h, &k3));
    let mut n = axpy(s, h / 6.0, &k1);
    n = axpy(&n, h / 3.0, &k2);
    n = axpy(&n, h / 3.0, &k3);
    n = axpy(&n, h / 6.0, &k4);
    n.fuel_attitude = n.fuel_attitude.normalize();
    n
}

/// Result of an envelope fit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnvelopeFit {
    /// Fitted growth rate σ of the nutation envelope [1/s] (negative: decay).
    pub growth_rate: f64,
    /// Envelope amplitude ratio over the fit window.
    pub amplitude_ratio: f64,
    /// Steps integrated.
    pub steps: usize,
}

/// Integrates from a transverse rate `omega1` [rad/s] for `duration` \[s\] with step `h` \[s\] and
/// fits ½ ln E(t) = σ t + c by least squares over t ≥ `settle` \[s\], where
/// E = ωᵀ J_tt ω is the carrier's transverse kinetic energy (constant for a pure rigid nutation
/// of an asymmetric body, so its logarithm is a straight line of slope 2σ).
///
/// # Errors
/// [`StabilityError::InvalidParameter`] for non-positive or inconsistent times.
pub fn fit_nutation_rate(
    sat: &Satellite,
    omega1: f64,
    duration: f64,
    settle: f64,
    h: f64,
) -> Result<EnvelopeFit, StabilityError> {
    crate::error::positive("step", h)?;
    if !(duration > settle && settle >= 0.0) {
        return Err(crate::error::invalid(
            "duration",
            duration,
            "must exceed the settling time",
        ));
    }
    let m = NonlinearModel::new(sat)?;
    let mut s = m.initial(omega1);
    let steps = (duration / h).round() as usize;
    let j = m.j_c;
    let (mut n, mut st, mut sy, mut stt, mut sty) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let (mut first, mut last) = (None, 0.0);
    for i in 1..=steps {
        s = rk4_step(&m, &s, h);
        let t = i as f64 * h;
        if t >= settle {
            let (w1, w2) = (s.omega.x, s.omega.y);
            let e = j[(0, 0)] * w1 * w1 + 2.0 * j[(0, 1)] * w1 * w2 + j[(1, 1)] * w2 * w2;
            let y = 0.5 * e.ln();
            first.get_or_insert(y);
            last = y;
            n += 1.0;
            st += t;
            sy += y;
            stt += t * t;
            sty += t * y;
        }
    }
    let slope = (n * sty - st * sy) / (n * stt - st * st);
    Ok(EnvelopeFit {
        growth_rate: slope,
        amplitude_ratio: (last - first.unwrap_or(last)).exp(),
        steps,
    })
}

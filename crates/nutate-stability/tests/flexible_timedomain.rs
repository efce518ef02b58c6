//! A second method for the flexible eigenvalue: time integration of the nonlinear rigid-body
//! (Euler) equations of the gyrostat with the linear modal equations of the array (the usual
//! hybrid-coordinate simulation), started on the linear nutation eigenvector at a
//! near-resonant point, against Re(N) and Im(N) of the eigen-analysis.

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use nutate_stability::flexible::{ArrayPreset, FlexibleConfig, ModeCounts, flexible_model};
use nutate_stability::{BodyMode, SatelliteConfig, analyze_model};

/// State: ω (platform body axes, rad/s), η (m), η̇ (m/s).
#[derive(Debug)]
struct Model {
    j: Matrix3<f64>,
    h: f64,
    /// Rows Hᵢ (kg·m), n × 3.
    hm: DMatrix<f64>,
    /// Inverse of the mass matrix [[J, Hᵀ], [H, M_ηη]].
    minv: DMatrix<f64>,
    c: DVector<f64>,
    k: DVector<f64>,
    n: usize,
}

impl Model {
    /// d/dt of (ω, η, η̇): J ω̇ + Hᵀ η̈ = −ω × (J ω + h e3 + Hᵀ η̇), M η̈ + H ω̇ = −C η̇ − K η.
    fn rate(&self, y: &DVector<f64>) -> DVector<f64> {
        let n = self.n;
        let w = Vector3::new(y[0], y[1], y[2]);
        let eta = y.rows(3, n);
        let etadot = y.rows(3 + n, n);
        let hq = self.hm.transpose() * etadot;
        let l = self.j * w + Vector3::new(hq[0], hq[1], hq[2] + self.h);
        let torque = -w.cross(&l);
        let mut rhs = DVector::zeros(3 + n);
        rhs.rows_mut(0, 3).copy_from(&torque);
        for i in 0..n {
            rhs[3 + i] = -self.c[i] * etadot[i] - self.k[i] * eta[i];
        }
        let acc = &self.minv * rhs;
        let mut d = DVector::zeros(3 + 2 * n);
        d.rows_mut(0, 3).copy_from(&acc.rows(0, 3));
        d.rows_mut(3, n).copy_from(&etadot);
        d.rows_mut(3 + n, n).copy_from(&acc.rows(3, n));
        d
    }
}

fn rk4(m: &Model, y: &DVector<f64>, dt: f64) -> DVector<f64> {
    let k1 = m.rate(y);
    let k2 = m.rate(&(y + &k1 * (0.5 * dt)));
    let k3 = m.rate(&(y + &k2 * (0.5 * dt)));
    let k4 = m.rate(&(y + &k3 * dt));
    y + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0)
}

#[test]
fn nonlinear_simulation_decays_at_the_flexible_nutation_eigenvalue() {
    // Damping only in the array (damper and fuel locked), 0.2 % per mode, low array (2,2,1),
    // f_N ≈ 0.51 Hz ≈ the first bending/twisting frequencies: "the appendage acts as an excellent
    // nutation damper".
    let mut cfg = SatelliteConfig::default();
    cfg.damper.mode = BodyMode::Locked;
    cfg.fuel.mode = BodyMode::Locked;
    cfg.rotor.inertia_ratio = Some(0.42);
    let flex = FlexibleConfig::new(ArrayPreset::Low, ModeCounts::new(2, 2, 1), 0.002);
    let fm = flexible_model(&cfg, &flex).unwrap();
    let rep = analyze_model(
        &fm.satellite,
        &fm.model,
        &cfg,
        nutate_stability::eigen::Solver::Auto,
    )
    .unwrap();
    let nut = rep.nutation().clone();
    let sys = fm.model.reduce().unwrap();
    let pairs =
        nutate_stability::eigen::eigenpairs(&sys.a, nutate_stability::eigen::Solver::Auto, 1e-9)
            .unwrap();
    let k = (0..pairs.values.len())
        .min_by(|&a, &b| {
            let d = |i: usize| {
                (pairs.values[i].re - nut.re).abs() + (pairs.values[i].im - nut.im).abs()
            };
            d(a).total_cmp(&d(b))
        })
        .unwrap();
    let v = &pairs.vectors[k];

    let n = fm.modes.len();
    let m = &fm.model;
    assert_eq!(
        m.dof(),
        2 + n,
        "only α1, α2 and the modes with locked damper and fuel"
    );
    let mut big = DMatrix::zeros(3 + n, 3 + n);
    for r in 0..3 {
        for c in 0..3 {
            big[(r, c)] = fm.satellite.inertia[(r, c)];
        }
    }
    let mut hm = DMatrix::zeros(n, 3);
    for (i, md) in fm.modes.iter().enumerate() {
        for a in 0..3 {
            hm[(i, a)] = md.angular_momentum[a];
            big[(3 + i, a)] = md.angular_momentum[a];
            big[(a, 3 + i)] = md.angular_momentum[a];
        }
        for j in 0..n {
            big[(3 + i, 3 + j)] = m.mass[(2 + i, 2 + j)];
        }
    }
    let model = Model {
        j: fm.satellite.inertia,
        h: m.gyroscopic[(0, 1)],
        hm,
        minv: big.try_inverse().unwrap(),
        c: DVector::from_fn(n, |i, _| m.damping[(2 + i, 2 + i)]),
        k: DVector::from_fn(n, |i, _| m.stiffness[(2 + i, 2 + i)]),
        n,
    };
    // Initial state: the real part of the eigenvector, scaled to |α̇| = 1e-4 rad/s (small enough
    // that the quadratic terms change the decay rate by ~1e-4 relative).
    let scale = 1e-4 / (v[0].norm_sqr() + v[1].norm_sqr()).sqrt();
    let mut y = DVector::zeros(3 + 2 * n);
    y[0] = v[0].re * scale;
    y[1] = v[1].re * scale;
    for i in 0..n {
        y[3 + n + i] = v[2 + i].re * scale; // rates
        y[3 + i] = v[2 + n + i].re * scale; // displacements (states after the n rates)
    }
    let dt = 0.005;
    let steps = (400.0 / dt) as usize;
    let mut prev = (y[0], y[0]);
    let mut peaks = Vec::new();
    for s in 0..steps {
        y = rk4(&model, &y, dt);
        let (a, b, c) = (prev.0, prev.1, y[0]);
        if s > 2 && b > a && b >= c {
            // Parabolic peak through the three samples.
            let denom = a - 2.0 * b + c;
            let off = if denom == 0.0 {
                0.0
            } else {
                0.5 * (a - c) / denom
            };
            let t = (s as f64 - 1.0 + off) * dt;
            peaks.push((t, b - 0.25 * (a - c) * off));
        }
        prev = (b, c);
    }
    let fit: Vec<(f64, f64)> = peaks
        .iter()
        .filter(|p| p.0 > 20.0)
        .map(|p| (p.0, p.1.ln()))
        .collect();
    let nf = fit.len() as f64;
    let (st, sl) = fit.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
    let (mt, ml) = (st / nf, sl / nf);
    let slope = fit.iter().map(|p| (p.0 - mt) * (p.1 - ml)).sum::<f64>()
        / fit.iter().map(|p| (p.0 - mt).powi(2)).sum::<f64>();
    let period = (fit.last().unwrap().0 - fit[0].0) / (nf - 1.0);
    let freq = std::f64::consts::TAU / period;
    println!(
        "Re N {:.10e} vs simulated {slope:.10e}; Im N {:.10} vs {freq:.10} rad/s ({} peaks)",
        nut.re,
        nut.im,
        fit.len()
    );
    // Tolerances: the decay over 380 s is a factor e^{0.69}, resolved by a regression over 188
    // peaks; RK4 at ω dt ≈ 0.016 has a phase/amplitude error ~1e-9 per period; the quadratic
    // terms of the Euler equations change the rate by O(|α̇|/ω_N)² ≈ 1e-9 at this amplitude.
    // Measured: 9e-9 (rate) and 4e-10 (frequency); asserted 1e-5 and 1e-6.
    assert!(nut.re < 0.0);
    assert!((slope / nut.re - 1.0).abs() < 1e-5);
    assert!((freq / nut.im - 1.0).abs() < 1e-6);
}

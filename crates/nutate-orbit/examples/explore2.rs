//! scratch
use nutate_orbit::config::*;
use nutate_orbit::simulate::Scenario;
use nutate_orbit::solve::estimate;
fn main() {
    for passes in [1, 2] {
        for sf in [SolveFor::Target, SolveFor::Both] {
            let mut cfg = OdConfig::default();
            cfg.estimator.ekf_passes = passes;
            if std::env::var("NOLT").is_ok() { cfg.measurements.light_time = false; }
            if std::env::var("EDIT0").is_ok() { cfg.estimator.edit_sigma = 0.0; }
            if std::env::var("SHORT").is_ok() { cfg.measurements.duration = 3.0*3600.0; }
            if let Ok(r) = std::env::var("RTOL") { cfg.estimator.integrator_rtol = r.parse().unwrap(); }
            let sc = Scenario::new(&cfg).unwrap();
            let sim = sc.simulate(cfg.measurements.seed).unwrap();
            let dim = nutate_orbit::estimate::dimension(sf);
            let g = if std::env::var("TRUTHSTART").is_ok() { sc.truth_vector(dim) } else { sc.initial_guess(dim, 7) };
            let t = std::time::Instant::now();
            let e = estimate(&sc, &sim.observations, EstimatorKind::Ekf, sf, &g).unwrap();
            let te = t.elapsed();
            let b = estimate(&sc, &sim.observations, EstimatorKind::Batch, sf, &g).unwrap();
            let d = &e.state - &b.state;
            let pinv = b.covariance.clone().try_inverse().unwrap();
            let truth = sc.truth_vector(dim);
            let ee = &e.state - &truth; let eb = &b.state - &truth;
            let nees = |x: &nalgebra::DVector<f64>, p: &nalgebra::DMatrix<f64>| { let pi = p.clone().try_inverse().unwrap(); (x.transpose()*pi*x)[(0,0)] };
            println!("  ekf sig {:?}", (0..dim).map(|i| format!("{:.3e}", e.covariance[(i,i)].sqrt())).collect::<Vec<_>>());
            println!("  bat sig {:?}", (0..dim).map(|i| format!("{:.3e}", b.covariance[(i,i)].sqrt())).collect::<Vec<_>>());
            println!("  d {:?}", d.iter().map(|v| format!("{:.3e}", v)).collect::<Vec<_>>());
            if dim == 6 {
                let (tf, xf) = e.report.final_state.clone().unwrap();
                let xf = nutate_orbit::State6::from_column_slice(&xf);
                let xb = sc.estimation.state_at(&xf, tf, 0.0).unwrap();
                let db = nalgebra::DVector::from_column_slice(xb.as_slice()) - &b.state;
                println!("  backprop-final vs batch metric {:.3}", (db.transpose()*&pinv*&db)[(0,0)]);
                let b0 = nutate_orbit::State6::from_column_slice(b.state.as_slice());
                let bf = sc.estimation.ephemeris_stm(&b0, 0.0, &[tf]).unwrap();
                let phi = nalgebra::DMatrix::from_column_slice(6,6,bf[0].1.as_slice());
                let pf = &phi * &b.covariance * phi.transpose();
                let run = e.filter.as_ref().unwrap();
                let df = nalgebra::DVector::from_column_slice((xf - bf[0].0).as_slice());
                println!("  final: filt vs batch metric(batch P) {:.3} metric(filter P) {:.3}", (df.transpose()*pf.clone().try_inverse().unwrap()*&df)[(0,0)], (df.transpose()*run.steps.last().unwrap().p.clone().try_inverse().unwrap()*&df)[(0,0)]);
            }
            println!("  used ekf {} batch {}", e.report.residuals.used, b.report.residuals.used);
            println!("passes {passes} {sf:?} ekf {te:?} diff-metric {:.3} |d| {:.3} ekfNEES {:.2} batchNEES {:.2} nis {:?} rot {:?}", (d.transpose()*&pinv*&d)[(0,0)], d.rows(0,3).norm(), nees(&ee,&e.covariance), nees(&eb,&b.covariance), e.report.mean_nis, e.report.common_rotation.as_ref().map(|c| c.1.clone()));
        }
    }
}

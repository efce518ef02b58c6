//! scratch
use nutate_orbit::config::*;
use nutate_orbit::estimate::{Problem, batch, ekf, smoother};
use nutate_orbit::simulate::Scenario;
use std::time::Instant;

fn truth_at_end(sc: &Scenario, sim: &nutate_orbit::simulate::Simulation, sf: SolveFor) -> nalgebra::DVector<f64> {
    let t = sim.observations.last().unwrap().t;
    let k = sim.times.iter().position(|&x| x == t).unwrap();
    let _ = sc;
    if sf == SolveFor::Target { nalgebra::DVector::from_column_slice(sim.target[k].as_slice()) } else {
        let mut v = nalgebra::DVector::zeros(12); v.rows_mut(0,6).copy_from(&sim.tracker[k]); v.rows_mut(6,6).copy_from(&sim.target[k]); v }
}
fn main() {
    let mut cfg = OdConfig::default();
    if let Ok(r) = std::env::var("RTOL") { cfg.estimator.integrator_rtol = r.parse().unwrap(); }
    let args: Vec<String> = std::env::args().collect();
    if args.len() > 1 && args[1] == "pm" {
        cfg.truth_force = nutate_orbit::force::ForceModel::point_mass();
        cfg.estimation_force = cfg.truth_force;
    }
    let sc = Scenario::new(&cfg).unwrap();
    let t = Instant::now();
    let sim = sc.simulate(1).unwrap();
    println!("sim {} obs in {:?}", sim.observations.len(), t.elapsed());
    for sf in [SolveFor::Target, SolveFor::Both] {
        let dim = nutate_orbit::estimate::dimension(sf);
        let pr = Problem::new(&sc.model, sc.estimation, &sim.observations, sf, sc.tracker0).unwrap();
        let x0 = sc.initial_guess(dim, 7);
        let truth = sc.truth_vector(dim);
        let p0 = sc.prior_covariance(dim);
        let mut x0 = x0.clone();
        for gauge in [GaugeKind::None, GaugeKind::APriori, GaugeKind::MinimumNorm] {
            let opts = batch::BatchOptions { gauge, prior: Some((x0.clone(), p0.clone())), fixed: vec![], edit_sigma: std::env::var("EDIT").map(|v| v.parse().unwrap()).unwrap_or(5.0), max_iterations: 20, convergence: 1e-3, rank_tolerance: 1e-9, weak_tolerance: 1e-5 };
            let t = Instant::now();
            match batch::fit(&pr, &x0, &opts) {
                Ok(s) => {
                    let e = s.state_vector() - &truth;
                    if gauge == GaugeKind::APriori { x0 = s.state_vector(); }
                    println!("{sf:?} {gauge:?} batch it {} {:?} err pos {:.3} {:.3} wrms {:.3}", s.iterations, t.elapsed(), e.rows(0,3).norm(), if dim==12 {e.rows(6,3).norm()} else {0.0}, s.stats.weighted_rms);
                    println!("  sv {:?}", s.observability.singular_values.iter().map(|v| format!("{v:.2e}")).collect::<Vec<_>>());
                    println!("  {}", s.observability.verdict);
                    println!("  cos {:?}", s.observability.rotation_cosines);
                    let c = s.covariance_matrix();
                    println!("  sig {:?}", (0..dim).map(|i| format!("{:.2}", c[(i,i)].sqrt())).collect::<Vec<_>>());
                }
                Err(e) => println!("{sf:?} {gauge:?} batch err {e}"),
            }
        }
        let eo = ekf::EkfOptions { gauge: GaugeKind::APriori, fixed: vec![], process_noise: 0.0, edit_sigma: 5.0, rank_tolerance: 1e-9, weak_tolerance: 1e-5 };
        let t = Instant::now();
        let run = ekf::run(&pr, &x0, &p0, &eo).unwrap();
        let el = t.elapsed();
        let sm = smoother::smooth(&pr, &run).unwrap();
        let e = &sm[0].x - &truth;
        println!("{sf:?} ekf {:?} nis {:.3} smoothed epoch err {:.3} wrms {:.3} used {}", el, run.mean_nis, e.rows(0,3).norm(), run.stats.weighted_rms, run.stats.used);
        println!("  {}", run.observability.verdict);
        let pinv = sm[0].p.clone().try_inverse().unwrap();
        println!("  smoothed NEES {:.2}", (e.transpose() * &pinv * &e)[(0,0)]);
        let last = run.steps.last().unwrap();
        let ef = &last.x - &truth_at_end(&sc, &sim, sf);
        let pinv = last.p.clone().try_inverse().unwrap();
        println!("  final filter err {:.3} NEES {:.2}", ef.rows(0,3).norm(), (ef.transpose() * &pinv * &ef)[(0,0)]);
        if dim == 12 {
            let w = nutate_orbit::observability::best_rotation(&sm[0].x, &truth);
            println!("  best rotation {:?} arcsec", w.map(|v| v.to_degrees()*3600.0));
        }
    }
}

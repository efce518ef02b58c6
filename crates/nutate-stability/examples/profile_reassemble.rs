//! Instruction-count harness for the builder's rebuilds (run under valgrind's cachegrind or
//! callgrind): `profile_reassemble [cold|reuse] [iterations]` assembles the paper's (2,2,1)
//! flexible satellite through the nutate-lagrange builder and eigen-analyses it, either cold
//! every time or reusing the family's records with the inertia ratio alternating between two
//! values (the bench `flexible_lagrange_reassemble_and_eigen_221_new_ratio`);
//! `profile_reassemble fig5 [points]` computes the c_d band of `points` members of the Fig. 5
//! set (spin rate 7.65 rad/s, R stepping from 0.2) through the builder, as the bench
//! `fig5_3_spins_x_100_ratios_one_core` (the main path) does for 300.

use nutate_core::Assembler;
use nutate_spacecraft::{AssemblyKind, ComponentAssembly, FlexibleConfig, ModeCounts, Spacecraft};
use nutate_stability::boundary::{BoundaryOptions, cd_band_of};
use nutate_stability::{Family, Parameter, Solver, analyze_model};
use std::hint::black_box;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let mode = args.next().unwrap_or_else(|| "reuse".into());
    let n: usize = args.next().map_or(Ok(10), |s| s.parse())?;
    if mode == "fig5" {
        let family = Family::new(&Spacecraft::default(), AssemblyKind::Lagrange)?;
        let opts = BoundaryOptions::default();
        for k in 0..n {
            let member = family
                .with_parameter(Parameter::SpinRate, 7.65)
                .with_parameter(Parameter::InertiaRatio, 0.2 + 0.009 * k as f64);
            black_box(cd_band_of(&member, &opts)?);
        }
        return Ok(());
    }
    let mut desc = Spacecraft::default();
    desc.satellite.flexible = FlexibleConfig::new(ModeCounts::new(2, 2, 1), 0.0);
    let family = Family::new(&desc, AssemblyKind::Lagrange)?;
    let members = [
        family.satellite(Some(0.8), None)?,
        family.satellite(Some(0.9), None)?,
    ];
    // One warm-up point records the expansions.
    black_box(family.model(&members[1])?);
    for k in 0..n {
        let sat = &members[k % 2];
        let t = if mode == "cold" {
            ComponentAssembly.assemble(sat)?
        } else {
            family.model(sat)?
        };
        black_box(analyze_model(sat, &t, Solver::Auto)?);
    }
    Ok(())
}

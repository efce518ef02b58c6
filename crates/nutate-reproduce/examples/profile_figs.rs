//! Instruction-count harness for the figure sets (run under valgrind's callgrind or
//! cachegrind, one thread): `profile_figs fig5 [reps]` computes the Fig. 5 boundary set of the
//! bench `rigid_boundary/fig5_3_spins_x_100_ratios_one_core` (3 spin rates × 100 inertia
//! ratios); `profile_figs fig6 [reps]` the Fig. 6 set of `flexible_fig6/fig6_boundary_set`;
//! `profile_figs fig10 [reps]` the flexible Fig. 10 set (R boundaries with rotor-only damping
//! over 11 spin rates, rigid and (1,1,1) high-frequency array).

use nutate_reproduce::series::flexible::{Fig6Options, Fig10Options, fig6, fig10};
use nutate_reproduce::series::rigid::fig5;
use nutate_spacecraft::config::PAPER_SPIN_RATES;
use nutate_spacecraft::{SatelliteConfig, Spacecraft};
use nutate_stability::boundary::BoundaryOptions;
use nutate_stability::sweep::{linspace, no_progress};
use std::hint::black_box;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let mode = args.next().unwrap_or_else(|| "fig5".into());
    let reps: usize = args.next().map_or(Ok(1), |s| s.parse())?;
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build_global()?;
    match mode.as_str() {
        "fig5" => {
            let desc = Spacecraft::default();
            let opts = BoundaryOptions::default();
            let ratios = linspace(0.2, 1.1, 100);
            for _ in 0..reps {
                black_box(fig5(
                    &desc,
                    &ratios,
                    &PAPER_SPIN_RATES,
                    &opts,
                    &no_progress,
                )?);
            }
        }
        "fig6" => {
            let base = SatelliteConfig::default();
            let opts = Fig6Options::default();
            for _ in 0..reps {
                black_box(fig6(&base, &opts)?);
            }
        }
        "fig10" => {
            let base = SatelliteConfig::default();
            let opts = Fig10Options::default();
            for _ in 0..reps {
                black_box(fig10(&base, &opts)?);
            }
        }
        other => return Err(format!("unknown mode {other:?} (fig5 | fig6 | fig10)").into()),
    }
    Ok(())
}

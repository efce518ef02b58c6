//! The tension sweep of Fig. 3: the first bending and twisting frequencies from near-zero
//! tension up to the Euler (bending critical) load.

use crate::config::{ArrayConfig, ModeClass};
use crate::critical::{critical_tension, euler_tension};
use crate::error::{ModesError, invalid};
use crate::frequencies::natural_frequencies_hz;
use serde::{Deserialize, Serialize};

/// Closest approach of the last sweep point to the Euler load (fraction of P_cr).
pub const SWEEP_END_GAP: f64 = 1e-6;

/// One tension of the sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepPoint {
    /// Tension per unit width P, N/m.
    pub tension_per_width: f64,
    /// The same in the paper's unit, lbf/ft.
    pub tension_lbf_per_ft: f64,
    /// Tension as a fraction of the Euler load P_cr = 2π²EI/(W L²).
    pub tension_ratio: f64,
    /// First bending frequencies, Hz.
    pub bending_hz: Vec<f64>,
    /// First twisting frequencies, Hz; empty where the twisting class has already buckled
    /// (a pinned tip buckles in twisting at 0.342 P_cr).
    pub twisting_hz: Vec<f64>,
}

/// Fig. 3 data for array `a`: `points` tensions P_j = P_cr·min(j/points, 1 − 10⁻⁶),
/// j = 1..=points, each with the first `modes` bending and twisting frequencies (Hz).
///
/// # Errors
/// Invalid array parameters, `points` or `modes` zero or too large.
pub fn tension_sweep(
    a: &ArrayConfig,
    points: usize,
    modes: usize,
) -> Result<Vec<SweepPoint>, ModesError> {
    if points == 0 || points > 100_000 {
        return Err(invalid(
            "points",
            points as f64,
            "must be between 1 and 100000",
        ));
    }
    if modes == 0 || modes > crate::MAX_MODES {
        return Err(invalid(
            "modes",
            modes as f64,
            &format!("must be between 1 and {}", crate::MAX_MODES),
        ));
    }
    let p_cr = euler_tension(a);
    let p_twist = critical_tension(a, ModeClass::Twisting)?;
    let mut out = Vec::with_capacity(points);
    for j in 1..=points {
        let ratio = (j as f64 / points as f64).min(1.0 - SWEEP_END_GAP);
        let mut arr = a.clone();
        arr.tension_per_width = ratio * p_cr;
        let twisting_hz = if arr.tension_per_width < p_twist {
            natural_frequencies_hz(&arr, ModeClass::Twisting, modes)?
        } else {
            Vec::new()
        };
        out.push(SweepPoint {
            tension_per_width: arr.tension_per_width,
            tension_lbf_per_ft: nutate_units::n_per_m_to_lbf_per_ft(arr.tension_per_width),
            tension_ratio: ratio,
            bending_hz: natural_frequencies_hz(&arr, ModeClass::Bending, modes)?,
            twisting_hz,
        });
    }
    Ok(out)
}

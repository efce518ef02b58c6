//! The two flexible wings as `nutate-lagrange` components, for the component assembly of the
//! satellite: each wing is a [`ModalAppendage`] (rigid wing + fixed-base modes from
//! `nutate-modes`) on a wing frame at its root. The modal coordinates are per wing,
//! `wing_a.<class><index>` and `wing_b.<class><index>` (group `appendage`), the paper's
//! ε_a, ε_b, μ_a, μ_b, ν_a, ν_b; the symmetric/antisymmetric combinations of [`super::wing`]
//! are an orthonormal change of these.

use super::ArrayModes;
use super::wing::{lagrange_wing, wing_frame_def};
use crate::config::ArrayMountConfig;
use crate::error::StabilityError;
use nutate_lagrange::components::ModalAppendage;
use nutate_lagrange::{FrameId, System};

/// Adds both wings to `sys` on the platform frame `platform` (whose origin is the rotor mass
/// centre, axes the platform's). The caller must leave the wings out of its rigid bodies.
///
/// # Errors
/// [`StabilityError::Assembly`] for a builder failure (duplicate names, invalid data).
pub fn add_wings(
    sys: &mut System,
    platform: FrameId,
    mount: &ArrayMountConfig,
    modes: &ArrayModes,
) -> Result<(), StabilityError> {
    let lag = |e: nutate_lagrange::LagrangeError| {
        StabilityError::Assembly(format!("flexible wings: {e}"))
    };
    for (name, positive) in [("wing_a", true), ("wing_b", false)] {
        let frame = sys
            .add_frame(wing_frame_def(name, platform, mount, positive))
            .map_err(lag)?;
        let app = ModalAppendage::new(
            sys,
            name,
            "appendage",
            frame,
            lagrange_wing(&modes.array, &modes.wing),
        )
        .map_err(lag)?;
        sys.add(app);
    }
    Ok(())
}

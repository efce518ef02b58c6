//! Built-in components: rigid body, particle, modal elastic appendage, springs and dampers on
//! coordinates or between points, and direct linear generalized forces.

mod coordinate;

pub use coordinate::{CoordinateDamper, CoordinateInertia, CoordinateSpring, LinearForce};

use crate::error::LagrangeError;

/// Checks that a parameter is finite and ≥ 0 (or > 0 when `strict`).
pub(crate) fn check_nonneg(
    component: &str,
    what: &str,
    value: f64,
    strict: bool,
) -> Result<(), LagrangeError> {
    let ok = value.is_finite() && if strict { value > 0.0 } else { value >= 0.0 };
    if ok {
        Ok(())
    } else {
        Err(LagrangeError::InvalidParameter {
            component: component.into(),
            what: what.into(),
            value,
            constraint: if strict {
                "finite and > 0"
            } else {
                "finite and >= 0"
            },
        })
    }
}

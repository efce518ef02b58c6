//! Prescribed motion helpers: the paper's Eq. 11 transformation from rotor-fixed to despun
//! coordinates, which removes the periodic coefficients a rotor-mounted body's equations have
//! in rotor-fixed coordinates.

use crate::jet::Jet;
use nutate_kinematics::Real;

/// Eq. 11: `[φ1, φ2] = C(ψ) [ξ1, ξ2]` with `C = [[cos ψ, sin ψ], [−sin ψ, cos ψ]]`.
///
/// `ψ` is the rotor angle relative to the despun platform (ψ₃ = ω_s t + β, e.g. from
/// [`Context::spinning`](crate::Context::spinning)); `ξ` are tilts measured in despun axes and
/// `φ` the same tilts in rotor axes (rad). All are jets, so φ̇ = C(ξ̇ + ψ̇ S ξ)-type rates come
/// out exactly. Use the returned φ as [`Angle::Custom`](crate::Angle::Custom) rotation angles
/// of the rotor-mounted body.
#[must_use]
pub fn despun_to_rotor(psi: &Jet, xi: [&Jet; 2]) -> [Jet; 2] {
    let (c, s) = (psi.cos(), psi.sin());
    let phi1 = &(&c * xi[0]) + &(&s * xi[1]);
    let phi2 = &(&c * xi[1]) - &(&s * xi[0]);
    [phi1, phi2]
}

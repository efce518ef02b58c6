//! A linear spring and dashpot between two points fixed in (possibly different) frames.

use super::check_nonneg;
use crate::component::{Component, Context, Contribution};
use crate::error::LagrangeError;
use crate::frame_state::FrameId;
use crate::jet::Jet;
use crate::key::CacheKey;
use nalgebra::Vector3;
use nutate_kinematics::Real;

/// A spring U = ½ k (ℓ − ℓ₀)² and dashpot R = ½ c ℓ̇² between point `a` of frame A and point `b`
/// of frame B (frame axes, m), with ℓ the distance (m), k in N/m and c in N s/m. The length
/// uses the series square root, so the points must not coincide at the nominal point.
#[derive(Debug, Clone, PartialEq)]
pub struct PointSpring {
    name: String,
    ends: [(FrameId, Vector3<f64>); 2],
    stiffness: f64,
    damping: f64,
    free_length: f64,
}

impl PointSpring {
    /// A spring between `a` (in frame `fa`) and `b` (in frame `fb`).
    ///
    /// # Errors
    /// [`LagrangeError::InvalidParameter`] for negative or non-finite k, c, ℓ₀ or points.
    pub fn new(
        name: &str,
        (fa, a): (FrameId, Vector3<f64>),
        (fb, b): (FrameId, Vector3<f64>),
        stiffness: f64,
        damping: f64,
        free_length: f64,
    ) -> Result<Self, LagrangeError> {
        check_nonneg(name, "stiffness", stiffness, false)?;
        check_nonneg(name, "damping", damping, false)?;
        check_nonneg(name, "free length", free_length, false)?;
        for c in a.iter().chain(b.iter()) {
            check_nonneg(name, "|end point component|", c.abs(), false)?;
        }
        Ok(Self {
            name: name.into(),
            ends: [(fa, a), (fb, b)],
            stiffness,
            damping,
            free_length,
        })
    }
}

impl Component for PointSpring {
    fn cache_key(&self) -> Option<CacheKey> {
        let Self {
            name,
            ends,
            stiffness,
            damping,
            free_length,
        } = self;
        Some(
            CacheKey::new("PointSpring")
                .with(name)
                .with(ends)
                .with(stiffness)
                .with(damping)
                .with(free_length),
        )
    }

    fn name(&self) -> &str {
        &self.name
    }
    fn contribute(&self, ctx: &Context<'_>, out: &mut Contribution) -> Result<(), LagrangeError> {
        let [(fa, a), (fb, b)] = &self.ends;
        let pa = ctx.frame(*fa)?.fixed_point(a);
        let pb = ctx.frame(*fb)?.fixed_point(b);
        let d: Vector3<Jet> = Vector3::from_fn(|k, _| &pa[k] - &pb[k]);
        let mut l2 = &d[0] * &d[0];
        l2 += &d[1] * &d[1];
        l2 += &d[2] * &d[2];
        if l2.value.constant_term() <= 0.0 {
            return Err(LagrangeError::SingularExpansion {
                component: self.name.clone(),
                what: "spring length (end points coincide)".into(),
            });
        }
        let length = l2.sqrt();
        let stretch = &length.value - &ctx.constant(self.free_length);
        out.add_potential((&stretch * &stretch).scale(0.5 * self.stiffness));
        out.add_dissipation((&length.rate * &length.rate).scale(0.5 * self.damping));
        Ok(())
    }
}

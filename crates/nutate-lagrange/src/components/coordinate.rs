//! Components acting directly on coordinates: generalized inertia, spring, viscous damper and
//! explicit linear generalized forces (for circulatory terms that no Rayleigh function gives).

use super::check_nonneg;
use crate::component::{Component, Context, Contribution, LinearCoefficients, Part};
use crate::coords::CoordId;
use crate::error::LagrangeError;
use crate::key::CacheKey;
use crate::series::Series;

/// Kinetic energy T = ½ J q̇² on one coordinate (J in kg or kg m²).
#[derive(Debug, Clone, PartialEq)]
pub struct CoordinateInertia {
    coordinate: CoordId,
    inertia: f64,
}

impl CoordinateInertia {
    /// A generalized inertia `inertia` (kg or kg m², > 0).
    ///
    /// # Errors
    /// [`LagrangeError::InvalidParameter`] for a non-positive or non-finite inertia.
    pub fn new(coordinate: CoordId, inertia: f64) -> Result<Self, LagrangeError> {
        check_nonneg("coordinate inertia", "inertia", inertia, true)?;
        Ok(Self {
            coordinate,
            inertia,
        })
    }
}

impl Component for CoordinateInertia {
    fn cache_key(&self) -> Option<CacheKey> {
        let Self {
            coordinate,
            inertia,
        } = self;
        Some(
            CacheKey::new("CoordinateInertia")
                .with(coordinate)
                .with(inertia),
        )
    }

    fn name(&self) -> &str {
        "coordinate inertia"
    }
    fn contribute(&self, ctx: &Context<'_>, out: &mut Contribution) -> Result<(), LagrangeError> {
        let v = ctx.qdot(self.coordinate)?;
        out.add_kinetic((&v * &v).scale(0.5 * self.inertia));
        Ok(())
    }

    /// The inertia J (kg or kg m²).
    fn linear_coefficients(&self) -> Option<LinearCoefficients> {
        Some(single(
            CacheKey::new("CoordinateInertia, linear").with(&self.coordinate),
            self.inertia,
        ))
    }

    /// Unit: ½ q̇²; nothing fixed.
    fn contribute_part(
        &self,
        part: Part,
        ctx: &Context<'_>,
        out: &mut Contribution,
    ) -> Result<(), LagrangeError> {
        if part == Part::Unit(0) {
            out.add_kinetic(half_square(&ctx.qdot(self.coordinate)?));
        }
        Ok(())
    }
}

/// ½ x², the unit part of the three one-coefficient components above and below.
fn half_square(x: &Series) -> Series {
    (x * x).scale(0.5)
}

/// One linear coefficient `value` with the structure `structure`.
fn single(structure: CacheKey, value: f64) -> LinearCoefficients {
    LinearCoefficients {
        structure,
        values: vec![value],
    }
}

/// Potential energy U = ½ k (q − q_free)² on one coordinate (k in N/m or N m/rad).
#[derive(Debug, Clone, PartialEq)]
pub struct CoordinateSpring {
    coordinate: CoordId,
    stiffness: f64,
    free_value: f64,
}

impl CoordinateSpring {
    /// A spring of stiffness `stiffness` (≥ 0) relaxed at `free_value` (m or rad).
    ///
    /// # Errors
    /// [`LagrangeError::InvalidParameter`] for a negative or non-finite stiffness.
    pub fn new(
        coordinate: CoordId,
        stiffness: f64,
        free_value: f64,
    ) -> Result<Self, LagrangeError> {
        check_nonneg("coordinate spring", "stiffness", stiffness, false)?;
        check_nonneg("coordinate spring", "|free value|", free_value.abs(), false)?;
        Ok(Self {
            coordinate,
            stiffness,
            free_value,
        })
    }
}

impl Component for CoordinateSpring {
    fn cache_key(&self) -> Option<CacheKey> {
        let Self {
            coordinate,
            stiffness,
            free_value,
        } = self;
        Some(
            CacheKey::new("CoordinateSpring")
                .with(coordinate)
                .with(stiffness)
                .with(free_value),
        )
    }

    fn name(&self) -> &str {
        "coordinate spring"
    }
    fn contribute(&self, ctx: &Context<'_>, out: &mut Contribution) -> Result<(), LagrangeError> {
        let s = ctx.q(self.coordinate)? - self.free_value;
        out.add_potential((&s * &s).scale(0.5 * self.stiffness));
        Ok(())
    }

    /// The stiffness k (N/m or N m/rad).
    fn linear_coefficients(&self) -> Option<LinearCoefficients> {
        Some(single(
            CacheKey::new("CoordinateSpring, linear")
                .with(&self.coordinate)
                .with(&self.free_value),
            self.stiffness,
        ))
    }

    /// Unit: ½ (q − q_free)²; nothing fixed.
    fn contribute_part(
        &self,
        part: Part,
        ctx: &Context<'_>,
        out: &mut Contribution,
    ) -> Result<(), LagrangeError> {
        if part == Part::Unit(0) {
            out.add_potential(half_square(&(ctx.q(self.coordinate)? - self.free_value)));
        }
        Ok(())
    }
}

/// Rayleigh dissipation R = ½ c q̇² on one coordinate (c in N s/m or N m s/rad), e.g. the
/// paper's damper force Q_δ = −c_d b_d² δ̇ (Eq. 9) with c = c_d b_d².
#[derive(Debug, Clone, PartialEq)]
pub struct CoordinateDamper {
    coordinate: CoordId,
    coefficient: f64,
}

impl CoordinateDamper {
    /// A viscous damper with coefficient `coefficient` (≥ 0).
    ///
    /// # Errors
    /// [`LagrangeError::InvalidParameter`] for a negative or non-finite coefficient.
    pub fn new(coordinate: CoordId, coefficient: f64) -> Result<Self, LagrangeError> {
        check_nonneg("coordinate damper", "coefficient", coefficient, false)?;
        Ok(Self {
            coordinate,
            coefficient,
        })
    }
}

impl Component for CoordinateDamper {
    fn cache_key(&self) -> Option<CacheKey> {
        let Self {
            coordinate,
            coefficient,
        } = self;
        Some(
            CacheKey::new("CoordinateDamper")
                .with(coordinate)
                .with(coefficient),
        )
    }

    fn name(&self) -> &str {
        "coordinate damper"
    }
    fn contribute(&self, ctx: &Context<'_>, out: &mut Contribution) -> Result<(), LagrangeError> {
        let v = ctx.qdot(self.coordinate)?;
        out.add_dissipation((&v * &v).scale(0.5 * self.coefficient));
        Ok(())
    }

    /// The coefficient c (N s/m or N m s/rad).
    fn linear_coefficients(&self) -> Option<LinearCoefficients> {
        Some(single(
            CacheKey::new("CoordinateDamper, linear").with(&self.coordinate),
            self.coefficient,
        ))
    }

    /// Unit: ½ q̇²; nothing fixed.
    fn contribute_part(
        &self,
        part: Part,
        ctx: &Context<'_>,
        out: &mut Contribution,
    ) -> Result<(), LagrangeError> {
        if part == Part::Unit(0) {
            out.add_dissipation(half_square(&ctx.qdot(self.coordinate)?));
        }
        Ok(())
    }
}

/// Explicit linear generalized forces `Q = −D q̇ − H q` given entry by entry — for
/// non-conservative forces with no Rayleigh function, such as the fuel's circulatory term of
/// Eq. 12. Entries are `(row, column, value)`; D and H need not be symmetric or skew (the
/// extraction splits any matrix into its symmetric and skew parts).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LinearForce {
    name: String,
    velocity: Vec<(CoordId, CoordId, f64)>,
    displacement: Vec<(CoordId, CoordId, f64)>,
}

impl LinearForce {
    /// An empty force set named `name`.
    #[must_use]
    pub fn new(name: &str) -> Self {
        Self {
            name: name.into(),
            ..Self::default()
        }
    }

    /// Adds Q_row −= value · q̇_col (value in the row's force per unit rate).
    ///
    /// # Errors
    /// [`LagrangeError::InvalidParameter`] for a non-finite value.
    pub fn velocity(
        mut self,
        row: CoordId,
        col: CoordId,
        value: f64,
    ) -> Result<Self, LagrangeError> {
        check_nonneg(&self.name, "|velocity coefficient|", value.abs(), false)?;
        self.velocity.push((row, col, value));
        Ok(self)
    }

    /// Adds Q_row −= value · q_col (value in the row's force per unit coordinate).
    ///
    /// # Errors
    /// [`LagrangeError::InvalidParameter`] for a non-finite value.
    pub fn displacement(
        mut self,
        row: CoordId,
        col: CoordId,
        value: f64,
    ) -> Result<Self, LagrangeError> {
        check_nonneg(&self.name, "|displacement coefficient|", value.abs(), false)?;
        self.displacement.push((row, col, value));
        Ok(self)
    }
}

impl Component for LinearForce {
    fn cache_key(&self) -> Option<CacheKey> {
        let Self {
            name,
            velocity,
            displacement,
        } = self;
        Some(
            CacheKey::new("LinearForce")
                .with(name)
                .with(velocity)
                .with(displacement),
        )
    }

    fn name(&self) -> &str {
        &self.name
    }
    fn contribute(&self, ctx: &Context<'_>, out: &mut Contribution) -> Result<(), LagrangeError> {
        for (row, col, v) in &self.velocity {
            let f: Series = ctx.qdot(*col)?.scale(-v);
            out.add_force(*row, f)?;
        }
        for (row, col, v) in &self.displacement {
            let q = ctx.q(*col)? - ctx.registry().get(*col)?.nominal;
            out.add_force(*row, q.scale(-v))?;
        }
        Ok(())
    }
}

//! Orbital elements ↔ Cartesian state.
//!
//! Two element sets:
//! * [`ClassicalElements`] — the paper's set m = (a, e, i, Ω, ω, T), T the epoch of perigee
//!   passage. It is singular for circular (ω, T undefined) and equatorial (Ω undefined)
//!   orbits — exactly the geostationary tracker — so it is used for input and output only.
//! * [`EquinoctialElements`] — (a, h, k, p, q, λ) of Broucke & Cefola (1972), with the
//!   retrograde factor I = ±1. Non-singular for e = 0 and i = 0 (I = +1) or i = π (I = −1);
//!   every conversion goes through them.
//!
//! Conventions where the classical angles are undefined (no NaN is ever produced): an
//! equatorial orbit has Ω = 0 (ω is then measured from the x axis); a circular orbit has
//! ω = 0 (T is then the epoch of passage through the node, or the x axis if also equatorial).

use crate::kepler::{eccentric_from_mean, wrap_pi};
use crate::{OrbitError, State6};
use nalgebra::{Matrix3, Vector3};
use std::f64::consts::{PI, TAU};

/// The paper's classical elements (SI: m, rad, s).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ClassicalElements {
    /// Semi-major axis a, m.
    pub semi_major_axis: f64,
    /// Eccentricity e (0 ≤ e < 1).
    pub eccentricity: f64,
    /// Inclination i, rad (0 ≤ i ≤ π).
    pub inclination: f64,
    /// Longitude of the ascending node Ω, rad.
    pub raan: f64,
    /// Argument of perigee ω, rad.
    pub arg_perigee: f64,
    /// Epoch of perigee passage T, s (same time origin as the state epoch).
    pub time_of_perigee: f64,
}

/// Equinoctial elements (Broucke & Cefola), SI: a in m, λ in rad.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EquinoctialElements {
    /// Semi-major axis a, m.
    pub a: f64,
    /// h = e sin(ω + IΩ).
    pub h: f64,
    /// k = e cos(ω + IΩ).
    pub k: f64,
    /// p = tan^I(i/2) sin Ω.
    pub p: f64,
    /// q = tan^I(i/2) cos Ω.
    pub q: f64,
    /// Mean longitude λ = M + ω + IΩ, rad.
    pub mean_longitude: f64,
    /// Retrograde factor I = −1 (for orbits near i = π) instead of +1.
    pub retrograde: bool,
}

fn finite(vals: &[f64], what: &str) -> Result<(), OrbitError> {
    if vals.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(OrbitError::NonFinite { what: what.into() })
    }
}

fn finite_state(x: &State6, what: &str) -> Result<(), OrbitError> {
    finite(x.as_slice(), what)
}

/// The semi-major axis of an ellipse, a > 0.
fn check_semi_major_axis(a: f64) -> Result<(), OrbitError> {
    if a <= 0.0 {
        return Err(OrbitError::invalid("semi_major_axis", a, "must be > 0"));
    }
    Ok(())
}

fn check_mu(mu: f64) -> Result<(), OrbitError> {
    if mu.is_finite() && mu > 0.0 {
        Ok(())
    } else {
        Err(OrbitError::invalid("mu", mu, "must be finite and > 0"))
    }
}

impl EquinoctialElements {
    fn factor(&self) -> f64 {
        if self.retrograde { -1.0 } else { 1.0 }
    }

    /// Equinoctial reference frame (f̂, ĝ, ŵ) as the columns of a matrix.
    #[must_use]
    pub fn frame(&self) -> Matrix3<f64> {
        let (p, q, fi) = (self.p, self.q, self.factor());
        let s = 1.0 / (1.0 + p * p + q * q);
        let f = Vector3::new(1.0 - p * p + q * q, 2.0 * p * q, -2.0 * fi * p) * s;
        let g = Vector3::new(2.0 * fi * p * q, (1.0 + p * p - q * q) * fi, 2.0 * q) * s;
        let w = Vector3::new(2.0 * p, -2.0 * q, (1.0 - p * p - q * q) * fi) * s;
        Matrix3::from_columns(&[f, g, w])
    }

    /// Checks the set describes an ellipse.
    ///
    /// # Errors
    /// [`OrbitError::NonFinite`], [`OrbitError::InvalidParameter`] (a ≤ 0, e ≥ 1).
    pub fn validate(&self) -> Result<(), OrbitError> {
        let vals = [self.a, self.h, self.k, self.p, self.q, self.mean_longitude];
        finite(&vals, "equinoctial elements")?;
        check_semi_major_axis(self.a)?;
        let e = self.h.hypot(self.k);
        if e >= 1.0 {
            return Err(OrbitError::invalid(
                "eccentricity",
                e,
                "an ellipse needs e < 1",
            ));
        }
        Ok(())
    }

    /// Cartesian state [r; v] (m, m/s) for gravitational parameter `mu` (m³/s²).
    ///
    /// # Errors
    /// As [`Self::validate`]; invalid `mu`.
    pub fn to_state(&self, mu: f64) -> Result<State6, OrbitError> {
        self.validate()?;
        check_mu(mu)?;
        let (a, h, k) = (self.a, self.h, self.k);
        // Eccentric longitude F: λ = F + h cos F − k sin F (Kepler's equation in these
        // variables) is E − e sin E = M shifted by ϖ = ω + IΩ.
        let e = h.hypot(k);
        let varpi = h.atan2(k);
        let ea = eccentric_from_mean(self.mean_longitude - varpi, e)?;
        let big_f = ea + varpi;
        let (sf, cf) = big_f.sin_cos();
        let root = (1.0 - h * h - k * k).sqrt();
        let beta = 1.0 / (1.0 + root);
        let n = (mu / (a * a * a)).sqrt();
        let r = a * (1.0 - k * cf - h * sf);
        let x1 = a * ((1.0 - h * h * beta) * cf + h * k * beta * sf - k);
        let y1 = a * ((1.0 - k * k * beta) * sf + h * k * beta * cf - h);
        let vx1 = a * a * n / r * (h * k * beta * cf - (1.0 - h * h * beta) * sf);
        let vy1 = a * a * n / r * ((1.0 - k * k * beta) * cf - h * k * beta * sf);
        let fr = self.frame();
        let (f, g) = (fr.column(0), fr.column(1));
        let pos = f * x1 + g * y1;
        let vel = f * vx1 + g * vy1;
        Ok(State6::new(pos.x, pos.y, pos.z, vel.x, vel.y, vel.z))
    }

    /// Equinoctial elements of a Cartesian state. `retrograde` is chosen automatically
    /// (I = −1 when the orbit normal points below the equator), so no inclination is singular.
    ///
    /// # Errors
    /// [`OrbitError::NonFinite`]; [`OrbitError::NotElliptic`] for e ≥ 1 or unbound energy;
    /// [`OrbitError::InvalidParameter`] for a rectilinear state (r ∥ v) or r = 0.
    pub fn from_state(x: &State6, mu: f64) -> Result<Self, OrbitError> {
        finite_state(x, "Cartesian state")?;
        check_mu(mu)?;
        let r = Vector3::new(x[0], x[1], x[2]);
        let v = Vector3::new(x[3], x[4], x[5]);
        let rn = r.norm();
        if rn == 0.0 {
            return Err(OrbitError::invalid("radius", rn, "must be > 0"));
        }
        let hv = r.cross(&v);
        let hn = hv.norm();
        if hn <= 1e-12 * rn * v.norm().max(1e-300) {
            return Err(OrbitError::invalid(
                "angular momentum",
                hn,
                "rectilinear motion has no orbit plane",
            ));
        }
        let energy = 0.5 * v.norm_squared() - mu / rn;
        let ev = v.cross(&hv) / mu - r / rn;
        let ecc = ev.norm();
        if energy >= 0.0 || ecc >= 1.0 {
            return Err(OrbitError::NotElliptic {
                eccentricity: ecc,
                energy,
            });
        }
        let a = -mu / (2.0 * energy);
        let w = hv / hn;
        let retrograde = w.z < 0.0;
        let fi = if retrograde { -1.0 } else { 1.0 };
        let p = w.x / (1.0 + fi * w.z);
        let q = -w.y / (1.0 + fi * w.z);
        let mut el = Self {
            a,
            h: 0.0,
            k: 0.0,
            p,
            q,
            mean_longitude: 0.0,
            retrograde,
        };
        let fr = el.frame();
        let (f, g) = (fr.column(0).into_owned(), fr.column(1).into_owned());
        let h = ev.dot(&g);
        let k = ev.dot(&f);
        let x1 = r.dot(&f);
        let y1 = r.dot(&g);
        let root = (1.0 - h * h - k * k).sqrt();
        let beta = 1.0 / (1.0 + root);
        let sf = h + ((1.0 - h * h * beta) * y1 - h * k * beta * x1) / (a * root);
        let cf = k + ((1.0 - k * k * beta) * x1 - h * k * beta * y1) / (a * root);
        let big_f = sf.atan2(cf);
        el.h = h;
        el.k = k;
        el.mean_longitude = big_f + h * cf - k * sf;
        Ok(el)
    }

    /// Classical elements, with the conventions of the module doc where angles are undefined.
    /// `epoch` (s) is the time of this element set; T is the latest perigee passage ≤ epoch.
    ///
    /// # Errors
    /// As [`Self::validate`]; invalid `mu`.
    pub fn to_classical(&self, mu: f64, epoch: f64) -> Result<ClassicalElements, OrbitError> {
        self.validate()?;
        check_mu(mu)?;
        let fi = self.factor();
        let e = self.h.hypot(self.k);
        let s = self.p.hypot(self.q);
        let inclination = if self.retrograde {
            PI - 2.0 * s.atan()
        } else {
            2.0 * s.atan()
        };
        // atan2(0, 0) = 0: the documented conventions Ω = 0 (equatorial), ω = 0 (circular).
        let raan = self.p.atan2(self.q).rem_euclid(TAU);
        let varpi = self.h.atan2(self.k);
        let arg_perigee = (varpi - fi * raan).rem_euclid(TAU);
        let mean_anomaly = (self.mean_longitude - varpi).rem_euclid(TAU);
        let n = (mu / self.a.powi(3)).sqrt();
        Ok(ClassicalElements {
            semi_major_axis: self.a,
            eccentricity: e,
            inclination,
            raan,
            arg_perigee,
            time_of_perigee: epoch - mean_anomaly / n,
        })
    }
}

impl ClassicalElements {
    /// Builds the set from the paper's units: a in Earth radii, angles in rad, T in s.
    #[must_use]
    pub fn from_paper_units(
        a_er: f64,
        e: f64,
        i: f64,
        raan: f64,
        arg_perigee: f64,
        t: f64,
    ) -> Self {
        Self {
            semi_major_axis: crate::constants::er_to_m(a_er),
            eccentricity: e,
            inclination: i,
            raan,
            arg_perigee,
            time_of_perigee: t,
        }
    }

    /// Semi-major axis in the paper's Earth radii.
    #[must_use]
    pub fn semi_major_axis_er(&self) -> f64 {
        crate::constants::m_to_er(self.semi_major_axis)
    }

    /// Checks the set describes an ellipse: a > 0, 0 ≤ e < 1, 0 ≤ i ≤ π, all finite.
    ///
    /// # Errors
    /// [`OrbitError::NonFinite`] or [`OrbitError::InvalidParameter`] naming the field.
    pub fn validate(&self) -> Result<(), OrbitError> {
        let vals = [
            self.semi_major_axis,
            self.eccentricity,
            self.inclination,
            self.raan,
            self.arg_perigee,
            self.time_of_perigee,
        ];
        finite(&vals, "classical elements")?;
        check_semi_major_axis(self.semi_major_axis)?;
        if !(0.0..1.0).contains(&self.eccentricity) {
            return Err(OrbitError::invalid(
                "eccentricity",
                self.eccentricity,
                "an ellipse needs 0 <= e < 1",
            ));
        }
        if !(0.0..=PI).contains(&self.inclination) {
            return Err(OrbitError::invalid(
                "inclination",
                self.inclination,
                "must be in [0, pi] rad",
            ));
        }
        Ok(())
    }

    /// Mean motion n = √(μ/a³), rad/s.
    #[must_use]
    pub fn mean_motion(&self, mu: f64) -> f64 {
        (mu / self.semi_major_axis.powi(3)).sqrt()
    }

    /// Equinoctial elements at time `t` (s): M = n (t − T). I = −1 when i > π/2.
    ///
    /// # Errors
    /// As [`Self::validate`]; invalid `mu`.
    pub fn to_equinoctial(&self, mu: f64, t: f64) -> Result<EquinoctialElements, OrbitError> {
        self.validate()?;
        check_mu(mu)?;
        let retrograde = self.inclination > 0.5 * PI;
        let fi = if retrograde { -1.0 } else { 1.0 };
        let tan_half = if retrograde {
            1.0 / (0.5 * self.inclination).tan()
        } else {
            (0.5 * self.inclination).tan()
        };
        let varpi = self.arg_perigee + fi * self.raan;
        let m = self.mean_motion(mu) * (t - self.time_of_perigee);
        Ok(EquinoctialElements {
            a: self.semi_major_axis,
            h: self.eccentricity * varpi.sin(),
            k: self.eccentricity * varpi.cos(),
            p: tan_half * self.raan.sin(),
            q: tan_half * self.raan.cos(),
            mean_longitude: wrap_pi(m + varpi),
            retrograde,
        })
    }

    /// Cartesian state at time `t` (s).
    ///
    /// # Errors
    /// As [`Self::validate`]; invalid `mu`.
    pub fn to_state(&self, mu: f64, t: f64) -> Result<State6, OrbitError> {
        self.to_equinoctial(mu, t)?.to_state(mu)
    }

    /// Classical elements of the Cartesian state `x` at time `t` (s).
    ///
    /// # Errors
    /// As [`EquinoctialElements::from_state`].
    pub fn from_state(x: &State6, mu: f64, t: f64) -> Result<Self, OrbitError> {
        EquinoctialElements::from_state(x, mu)?.to_classical(mu, t)
    }

    /// Cartesian state by the textbook perifocal route r = R3(−Ω) R1(−i) R3(−ω) r_pf — an
    /// independent second method used to check the equinoctial path.
    ///
    /// # Errors
    /// As [`Self::validate`].
    pub fn to_state_perifocal(&self, mu: f64, t: f64) -> Result<State6, OrbitError> {
        self.validate()?;
        let (a, e) = (self.semi_major_axis, self.eccentricity);
        let n = self.mean_motion(mu);
        let ea = eccentric_from_mean(n * (t - self.time_of_perigee), e)?;
        let (se, ce) = ea.sin_cos();
        let b = a * (1.0 - e * e).sqrt();
        let r_pf = Vector3::new(a * (ce - e), b * se, 0.0);
        let edot = n / (1.0 - e * ce);
        let v_pf = Vector3::new(-a * se * edot, b * ce * edot, 0.0);
        let rot = rot_z(self.raan) * rot_x(self.inclination) * rot_z(self.arg_perigee);
        let r = rot * r_pf;
        let v = rot * v_pf;
        Ok(State6::new(r.x, r.y, r.z, v.x, v.y, v.z))
    }
}

/// Active rotation about z by `angle` (rad).
#[must_use]
pub fn rot_z(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Active rotation about x by `angle` (rad).
#[must_use]
pub fn rot_x(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constants::MU_EARTH;
    use proptest::prelude::*;

    fn rel_err(a: &State6, b: &State6) -> f64 {
        let dr = (a.fixed_rows::<3>(0) - b.fixed_rows::<3>(0)).norm() / b.fixed_rows::<3>(0).norm();
        let dv = (a.fixed_rows::<3>(3) - b.fixed_rows::<3>(3)).norm() / b.fixed_rows::<3>(3).norm();
        dr.max(dv)
    }

    #[test]
    fn geostationary_has_no_nan_and_round_trips() {
        let geo = ClassicalElements {
            semi_major_axis: 42_164_172.0,
            eccentricity: 0.0,
            inclination: 0.0,
            raan: 0.0,
            arg_perigee: 0.0,
            time_of_perigee: 0.0,
        };
        let x = geo.to_state(MU_EARTH, 1000.0).unwrap();
        assert!(x.iter().all(|v| v.is_finite()));
        let back = ClassicalElements::from_state(&x, MU_EARTH, 1000.0).unwrap();
        assert!(back.eccentricity < 1e-12 && back.inclination < 1e-12);
        // Circular + equatorial: all of the longitude sits in T (Ω = ω = 0 by convention).
        let x2 = back.to_state(MU_EARTH, 1000.0).unwrap();
        assert!(rel_err(&x2, &x) < 1e-14);
        // Circular speed √(μ/a) exactly.
        let v = x.fixed_rows::<3>(3).norm();
        assert!((v - (MU_EARTH / 42_164_172.0f64).sqrt()).abs() < 1e-9);
    }

    #[test]
    fn rejects_bad_ellipses() {
        let mut el = ClassicalElements {
            semi_major_axis: 7e6,
            eccentricity: 1.0,
            inclination: 0.5,
            raan: 0.0,
            arg_perigee: 0.0,
            time_of_perigee: 0.0,
        };
        assert!(matches!(
            el.validate(),
            Err(OrbitError::InvalidParameter { .. })
        ));
        el.eccentricity = 0.1;
        el.semi_major_axis = -1.0;
        assert!(el.to_state(MU_EARTH, 0.0).is_err());
        el.semi_major_axis = f64::NAN;
        assert!(matches!(
            el.to_state(MU_EARTH, 0.0),
            Err(OrbitError::NonFinite { .. })
        ));
        // Escape speed state → NotElliptic.
        let r = 7e6;
        let ve = (2.0 * MU_EARTH / r).sqrt() * 1.01;
        let x = State6::new(r, 0.0, 0.0, 0.0, ve, 0.0);
        assert!(matches!(
            EquinoctialElements::from_state(&x, MU_EARTH),
            Err(OrbitError::NotElliptic { .. })
        ));
        let bad = State6::new(f64::NAN, 0.0, 0.0, 0.0, 1.0, 0.0);
        assert!(EquinoctialElements::from_state(&bad, MU_EARTH).is_err());
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]
        /// The equinoctial path agrees with the textbook perifocal rotation (independent method),
        /// and Cartesian → classical → Cartesian round-trips, for direct and retrograde orbits.
        #[test]
        fn equinoctial_matches_perifocal(
            a in 6.6e6f64..5e7, e in 0.0f64..0.95, i in 0.0f64..PI,
            raan in 0.0f64..TAU, argp in 0.0f64..TAU, t in -1e5f64..1e5,
        ) {
            let el = ClassicalElements { semi_major_axis: a, eccentricity: e, inclination: i,
                raan, arg_perigee: argp, time_of_perigee: 0.0 };
            let x1 = el.to_state(MU_EARTH, t).unwrap();
            let x2 = el.to_state_perifocal(MU_EARTH, t).unwrap();
            // Both evaluate the same closed form; rounding of angles of size ~10³ rad (n t)
            // leaves ~1e-13 relative, amplified near perigee of e = 0.95 by (1+e)/(1−e) ≈ 39.
            prop_assert!(rel_err(&x1, &x2) < 1e-11, "{}", rel_err(&x1, &x2));
            let back = ClassicalElements::from_state(&x1, MU_EARTH, t).unwrap();
            let x3 = back.to_state(MU_EARTH, t).unwrap();
            prop_assert!(rel_err(&x3, &x1) < 1e-11, "{}", rel_err(&x3, &x1));
            prop_assert!((back.semi_major_axis - a).abs() < 1e-9 * a);
            prop_assert!((back.eccentricity - e).abs() < 1e-10);
            prop_assert!((back.inclination - i).abs() < 1e-7);
        }
    }
}

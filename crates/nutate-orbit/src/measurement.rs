//! Range measurements: satellite-to-satellite (the paper's ρ) and optional ground stations.
//!
//! One-way range, time-tagged at reception t: the signal leaves the emitter at t − τ and
//! ρ = |r_e(t − τ) − r_r(t)| = c τ (light-time equation, solved by fixed-point iteration,
//! which contracts by |v|/c ≈ 1e-5 per pass). The emitter's state at t − τ comes from a
//! second-order Taylor expansion about t with the model acceleration; τ < 0.2 s, so the
//! neglected term (jerk · τ³/6 ≲ 1e-6 m) is far below the 10 m noise (a test checks it
//! against exact propagation). Partials follow from dρ (1 + u·v_e/c) = u·(δr_e − δr_r), with
//! δr_e = δr(t) − τ δv(t).

use crate::constants::{FLATTENING, OMEGA_EARTH, R_EARTH, SPEED_OF_LIGHT};
use crate::force::ForceModel;
use crate::{OrbitError, State6};
use nalgebra::{RowVector6, Vector3};
use serde::{Deserialize, Serialize};

/// Which satellite.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Satellite {
    /// The synchronous tracking satellite S.
    Tracker,
    /// The subsynchronous target satellite T.
    Target,
}

/// What a range measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Link {
    /// Target → tracker (the paper's measurement).
    Crosslink,
    /// Satellite → ground station `station` (index into the model's stations).
    Ground {
        /// Station index.
        station: usize,
        /// Which satellite emits.
        satellite: Satellite,
    },
}

/// One range observation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Observation {
    /// Reception time, s from the scenario epoch.
    pub t: f64,
    /// What was measured.
    pub link: Link,
    /// Observed range ρ_o, m.
    pub range: f64,
    /// Standard deviation of the range noise, m.
    pub sigma: f64,
}

/// A ground station (geodetic WGS-84 coordinates).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GroundStation {
    /// Name (for reports).
    pub name: String,
    /// Geodetic latitude, degrees.
    pub latitude_deg: f64,
    /// East longitude, degrees.
    pub longitude_deg: f64,
    /// Height above the ellipsoid, m.
    pub altitude: f64,
    /// Elevation mask, degrees.
    pub elevation_mask_deg: f64,
}

impl Default for GroundStation {
    fn default() -> Self {
        Self {
            name: "station".into(),
            latitude_deg: 0.0,
            longitude_deg: 0.0,
            altitude: 0.0,
            elevation_mask_deg: 10.0,
        }
    }
}

impl GroundStation {
    /// Earth-fixed position (m) and local up unit vector.
    #[must_use]
    pub fn ecef(&self) -> (Vector3<f64>, Vector3<f64>) {
        let (lat, lon) = (
            self.latitude_deg.to_radians(),
            self.longitude_deg.to_radians(),
        );
        let e2 = FLATTENING * (2.0 - FLATTENING);
        let n = R_EARTH / (1.0 - e2 * lat.sin().powi(2)).sqrt();
        let up = Vector3::new(lat.cos() * lon.cos(), lat.cos() * lon.sin(), lat.sin());
        let r = Vector3::new(
            (n + self.altitude) * lat.cos() * lon.cos(),
            (n + self.altitude) * lat.cos() * lon.sin(),
            (n * (1.0 - e2) + self.altitude) * lat.sin(),
        );
        (r, up)
    }
}

/// The computed range ρ_c and its partials with respect to both states at reception time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Prediction {
    /// Computed range, m.
    pub range: f64,
    /// ∂ρ/∂x_S (tracker state at t), [1, s].
    pub d_tracker: RowVector6<f64>,
    /// ∂ρ/∂x_T (target state at t), [1, s].
    pub d_target: RowVector6<f64>,
    /// Whether the line of sight is clear (Earth + grazing height, or elevation mask).
    pub visible: bool,
    /// Light time τ, s.
    pub light_time: f64,
}

/// The measurement model every estimator uses.
pub trait MeasurementModel {
    /// Predicts the observable of `link` at reception time `t` from both satellites' states
    /// at `t`.
    ///
    /// # Errors
    /// [`OrbitError`] for an invalid link (unknown station) or non-finite states.
    fn predict(
        &self,
        t: f64,
        link: &Link,
        tracker: &State6,
        target: &State6,
    ) -> Result<Prediction, OrbitError>;
}

/// One-way range model with light time, occultation and ground stations.
#[derive(Debug, Clone, PartialEq)]
pub struct RangeModel {
    /// Solve the light-time equation (otherwise instantaneous geometric range).
    pub light_time: bool,
    /// Height above the equatorial radius the line of sight must clear, m.
    pub graze_height: f64,
    /// Ground stations.
    pub stations: Vec<GroundStation>,
    /// Earth rotation angle at t = 0 (Greenwich sidereal angle), rad.
    pub gmst0: f64,
    /// Force model for the emitter's acceleration in the light-time Taylor expansion.
    pub force: ForceModel,
}

struct OneWay {
    range: f64,
    d_emitter: RowVector6<f64>,
    d_receiver_pos: nalgebra::RowVector3<f64>,
    tau: f64,
    r_emit: Vector3<f64>,
}

impl RangeModel {
    fn one_way(&self, emitter: &State6, r_recv: &Vector3<f64>) -> OneWay {
        let r = Vector3::new(emitter[0], emitter[1], emitter[2]);
        let v = Vector3::new(emitter[3], emitter[4], emitter[5]);
        let (mut r_e, mut v_e, mut tau) = (r, v, 0.0);
        if self.light_time {
            let a = self.force.acceleration(&r);
            tau = (r - r_recv).norm() / SPEED_OF_LIGHT;
            for _ in 0..4 {
                r_e = r - v * tau + 0.5 * a * tau * tau;
                tau = (r_e - r_recv).norm() / SPEED_OF_LIGHT;
            }
            r_e = r - v * tau + 0.5 * a * tau * tau;
            v_e = v - a * tau;
        }
        let d = r_e - r_recv;
        let range = d.norm();
        let u = d / range;
        let scale = if self.light_time {
            1.0 / (1.0 + u.dot(&v_e) / SPEED_OF_LIGHT)
        } else {
            1.0
        };
        let ut = u.transpose() * scale;
        let mut d_emitter = RowVector6::zeros();
        d_emitter.fixed_columns_mut::<3>(0).copy_from(&ut);
        d_emitter.fixed_columns_mut::<3>(3).copy_from(&(-tau * ut));
        OneWay {
            range,
            d_emitter,
            d_receiver_pos: -ut,
            tau,
            r_emit: r_e,
        }
    }

    /// Whether the segment a–b clears the sphere of radius R_E + graze_height.
    #[must_use]
    pub fn line_of_sight_clear(&self, a: &Vector3<f64>, b: &Vector3<f64>) -> bool {
        let d = b - a;
        let s = (-a.dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
        (a + s * d).norm() > R_EARTH + self.graze_height
    }

    /// Inertial position and up vector of station `i` at time `t`.
    ///
    /// # Errors
    /// [`OrbitError::InvalidParameter`] for an unknown station index.
    pub fn station_inertial(
        &self,
        i: usize,
        t: f64,
    ) -> Result<(Vector3<f64>, Vector3<f64>), OrbitError> {
        let st = self
            .stations
            .get(i)
            .ok_or_else(|| OrbitError::invalid("station", i as f64, "no such ground station"))?;
        let (r, up) = st.ecef();
        let rot =
            nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), self.gmst0 + OMEGA_EARTH * t);
        Ok((rot * r, rot * up))
    }
}

fn finite(x: &State6, what: &str) -> Result<(), OrbitError> {
    if x.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(OrbitError::NonFinite { what: what.into() })
    }
}

impl MeasurementModel for RangeModel {
    fn predict(
        &self,
        t: f64,
        link: &Link,
        tracker: &State6,
        target: &State6,
    ) -> Result<Prediction, OrbitError> {
        finite(tracker, "tracker state")?;
        finite(target, "target state")?;
        match *link {
            Link::Crosslink => {
                let r_s = Vector3::new(tracker[0], tracker[1], tracker[2]);
                let ow = self.one_way(target, &r_s);
                let mut d_tracker = RowVector6::zeros();
                d_tracker
                    .fixed_columns_mut::<3>(0)
                    .copy_from(&ow.d_receiver_pos);
                Ok(Prediction {
                    range: ow.range,
                    d_tracker,
                    d_target: ow.d_emitter,
                    visible: self.line_of_sight_clear(&r_s, &ow.r_emit),
                    light_time: ow.tau,
                })
            }
            Link::Ground { station, satellite } => {
                let (r_g, up) = self.station_inertial(station, t)?;
                let emitter = match satellite {
                    Satellite::Tracker => tracker,
                    Satellite::Target => target,
                };
                let ow = self.one_way(emitter, &r_g);
                let los = (ow.r_emit - r_g) / ow.range;
                let mask = self.stations[station].elevation_mask_deg.to_radians();
                let visible = los.dot(&up) >= mask.sin();
                let zero = RowVector6::zeros();
                let (d_tracker, d_target) = match satellite {
                    Satellite::Tracker => (ow.d_emitter, zero),
                    Satellite::Target => (zero, ow.d_emitter),
                };
                Ok(Prediction {
                    range: ow.range,
                    d_tracker,
                    d_target,
                    visible,
                    light_time: ow.tau,
                })
            }
        }
    }
}

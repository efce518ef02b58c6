//! The flexible solar array in the satellite model, in hybrid coordinates (Likins; the paper's
//! Eqs. 5–7): discrete attitude, damper and fuel coordinates for the rigid parts and
//! fixed-base modal coordinates ε (bending), μ (twisting), ν (lateral) for the two wings, with
//! the continuum mode shapes and modal integrals of `nutate-modes`.
//!
//! Pipeline: [`ArrayModes::new`] computes one wing's modes (once per array);
//! [`FlexibleModel::build`] places both wings on the resolved satellite (mount geometry,
//! mass-centre correction), checks the balance conditions that decouple the spin variables,
//! and appends the transverse-subsystem modal coordinates to the rigid model of
//! [`crate::reference`] ([`couple::couple_modes`]); [`analyze_flexible`] runs the eigen-analysis
//! of [`crate::analysis`]. [`boundary`] finds c_d and R boundaries; [`figures`] returns the
//! Fig. 6, 8, 9 and 10 (flexible) data series. See `docs/flexible.md`.
//!
//! ```
//! use nutate_stability::flexible::{analyze_flexible, ArrayPreset, FlexibleConfig, ModeCounts};
//! use nutate_stability::SatelliteConfig;
//! let cfg = SatelliteConfig::default();
//! let flex = FlexibleConfig::new(ArrayPreset::High, ModeCounts::new(1, 1, 1), 0.0);
//! let report = analyze_flexible(&cfg, &flex).unwrap();
//! // The nutation mode is still identified; the undamped purely-appendage modes are neutral.
//! assert!(report.nutation().frequency > 0.0);
//! assert!(report.verdict.max_growth_rate < 1e-3);
//! ```

pub mod boundary;
pub mod config;
pub mod couple;
pub mod figures;
pub mod lagrange;
pub mod nonlinear;
pub mod refine;
pub mod wing;

pub use config::{ArrayPreset, FlexibleConfig, ModeCounts, ModeDamping};
pub use couple::{MassMover, couple_modes};
pub use wing::{SatelliteMode, Symmetry, satellite_modes, wing_modes};

use crate::SatelliteConfig;
use crate::analysis::{EigenReport, analyze_model};
use crate::eigen::Solver;
use crate::error::StabilityError;
use crate::model::MatrixModel;
use crate::satellite::Satellite;
use nalgebra::{DMatrix, Vector3};
use nutate_damping::ModalDampingConfig;
use nutate_modes::ArrayConfig;
use nutate_modes::shapes::ModalData;
use serde::Serialize;

/// One wing's fixed-base modes (wing axes, about the root), computed once per array.
#[derive(Debug, Clone, PartialEq)]
pub struct ArrayModes {
    /// The array (with the mode counts used).
    pub array: ArrayConfig,
    /// Mode counts (n_bend, n_twist, n_lat).
    pub counts: ModeCounts,
    /// The modes, bending then twisting then lateral.
    pub wing: Vec<ModalData>,
}

impl ArrayModes {
    /// The modes of the array a flexible configuration names.
    ///
    /// # Errors
    /// Invalid section or `nutate-modes` failures.
    pub fn new(flex: &FlexibleConfig) -> Result<Self, StabilityError> {
        if let Some(e) = flex.validate().into_iter().next() {
            return Err(e);
        }
        let array = flex.array_config()?;
        let c = flex.modes;
        let wing = wing_modes(&array, [c.bending, c.twisting, c.lateral])?;
        Ok(Self {
            array,
            counts: c,
            wing,
        })
    }

    /// The lowest fixed-base frequency of the retained modes (rad/s).
    #[must_use]
    pub fn lowest_frequency(&self) -> f64 {
        self.wing
            .iter()
            .map(|m| m.frequency_rad_s)
            .fold(f64::INFINITY, f64::min)
    }
}

/// The satellite configuration with the rigid wing replaced by the modes array's geometry and
/// densities, so that the rigid and flexible models carry the same wing.
#[must_use]
pub fn synced_config(cfg: &SatelliteConfig, array: &ArrayConfig) -> SatelliteConfig {
    let mut c = cfg.clone();
    let w = &mut c.arrays;
    w.enabled = true;
    w.length = array.length;
    w.width = array.width;
    w.blanket_areal_density = array.blanket_areal_density;
    w.boom_line_density = array.boom_line_density;
    w.boom_count = 2;
    w.tip_mass = array.tip_mass;
    c
}

/// How the satellite modes split under the balance conditions.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModalDecoupling {
    /// Modes coupled to the transverse (nutation) variables α1, α2 or to other transverse
    /// coordinates through the mass-centre correction: in the model.
    pub transverse: Vec<String>,
    /// Modes coupled to neither subsystem (purely appendage motion): in the model, neutral
    /// when undamped.
    pub uncoupled: Vec<String>,
    /// Modes coupled only to the spin axis α3 (e.g. antisymmetric bending): they belong to the
    /// spin subsystem and are left out of the transverse model.
    pub spin: Vec<String>,
}

/// A flexible satellite: the resolved rigid data and the hybrid-coordinate model.
#[derive(Debug, Clone, PartialEq)]
pub struct FlexibleModel {
    /// The resolved satellite (rigid wing geometry synced to the array).
    pub satellite: Satellite,
    /// The transverse model: rigid coordinates then the modal coordinates.
    pub model: MatrixModel,
    /// The modal coordinates in the model, in order.
    pub modes: Vec<SatelliteMode>,
    /// The split of all modes by the balance conditions.
    pub decoupling: ModalDecoupling,
}

/// Relative threshold below which a coupling coefficient counts as zero.
const COUPLING_TOL: f64 = 1e-12;

impl FlexibleModel {
    /// Builds the hybrid-coordinate model of a satellite resolved from `cfg` (rigid wings
    /// synced with [`synced_config`]; `cfg.array_mount` gives the mount geometry) with the
    /// wing modes `modes` and one structural damping ratio ζ (fraction of critical) per wing
    /// mode, in the order of `modes.wing` (see [`FlexibleConfig::wing_damping_ratios`]).
    ///
    /// # Errors
    /// [`StabilityError::NotDecoupled`] if a mode couples both to the spin axis and to the
    /// transverse variables (unbalanced mount or cant); [`StabilityError::InvalidParameter`]
    /// for a wrong number of damping ratios; rigid-model failures.
    pub fn build(
        cfg: &SatelliteConfig,
        sat: &Satellite,
        modes: &ArrayModes,
        damping_ratios: &[f64],
    ) -> Result<Self, StabilityError> {
        if damping_ratios.len() != modes.wing.len() {
            return Err(crate::error::invalid(
                "modal damping ratios",
                damping_ratios.len() as f64,
                &format!("need one per wing mode ({})", modes.wing.len()),
            ));
        }
        let rigid = crate::reference::rigid_model(sat)?;
        let cm = Vector3::from(sat.mass_centre);
        let mount = &cfg.array_mount;
        let all = satellite_modes(&modes.wing, mount, &cm);
        let movers = damper_movers(sat, &rigid);
        let (decoupling, keep) =
            classify(&ModalCouplings::of_modes(&all, &movers, sat.total_mass))?;
        let kept: Vec<SatelliteMode> = all
            .into_iter()
            .zip(&keep)
            .filter(|(_, k)| **k)
            .map(|(m, _)| m)
            .collect();
        let names: Vec<&str> = kept.iter().map(|m| m.name.as_str()).collect();
        let masses: Vec<f64> = kept.iter().map(|m| m.modal_mass).collect();
        let freqs: Vec<f64> = kept.iter().map(|m| m.frequency).collect();
        // Each combination takes the ζ of its wing mode.
        let per_mode: Vec<f64> = kept
            .iter()
            .map(|k| {
                modes
                    .wing
                    .iter()
                    .position(|w| w.class == k.class && w.index == k.index)
                    .map_or(0.0, |i| damping_ratios[i])
            })
            .collect();
        let damping = ModalDampingConfig {
            damping_ratio: 0.0,
            per_mode,
        }
        .damper(&names, &masses, &freqs)
        .map_err(|e| StabilityError::Assembly(format!("modal damping: {e}")))?;
        let attitude = [index(&rigid, "alpha1")?, index(&rigid, "alpha2")?];
        let model = couple_modes(
            &rigid,
            attitude,
            &kept,
            damping.coefficients(),
            sat.total_mass,
            &movers,
        )?;
        Ok(Self {
            satellite: sat.clone(),
            model,
            modes: kept,
            decoupling,
        })
    }
}

fn index(m: &MatrixModel, name: &str) -> Result<usize, StabilityError> {
    m.index(name)
        .ok_or_else(|| StabilityError::Assembly(format!("rigid model has no coordinate {name}")))
}

/// The damper particle's first-moment rates: it sits at L1 e3 + b_d (δ2, −δ1, 0).
fn damper_movers(sat: &Satellite, rigid: &MatrixModel) -> Vec<MassMover> {
    let Some(d) = sat.damper.as_ref() else {
        return Vec::new();
    };
    let mut out = Vec::new();
    let s = d.mass * d.arm_length;
    if let Some(i) = rigid.index("delta1") {
        out.push(MassMover {
            coordinate: i,
            first_moment_rate: Vector3::new(0.0, -s, 0.0),
        });
    }
    if let Some(i) = rigid.index("delta2") {
        out.push(MassMover {
            coordinate: i,
            first_moment_rate: Vector3::new(s, 0.0, 0.0),
        });
    }
    out
}

/// The couplings of the modal coordinates that decide the balance conditions, as entries of
/// the linear equations: the common ground of [`FlexibleModel::build`] (formed from P and H)
/// and of the component assembly (read off the linearized matrices,
/// [`lagrange::modal_couplings`]), both classified by [`classify`].
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ModalCouplings {
    /// Mode names.
    pub names: Vec<String>,
    /// Coupling of each mode to the spin subsystem, M[α3, η_i] = H_3 (kg·m).
    pub spin: Vec<f64>,
    /// Largest |coupling| of each mode to a rigid transverse coordinate: M[α1|α2, η_i] = H_1,2
    /// and the mass-centre terms M[q, η_i] = −(∂S/∂q)·P_i/m of mass-moving coordinates (kg·m).
    pub transverse: Vec<f64>,
    /// Mode–mode couplings M[η_i, η_j] = −P_i·P_j/m for i ≠ j (kg; the diagonal is unused).
    pub modal: DMatrix<f64>,
    /// Modal masses (kg), the scale of `modal`.
    pub modal_mass: Vec<f64>,
}

impl ModalCouplings {
    /// From the placed modes and the other mass-moving coordinates (Eq. 7's terms).
    fn of_modes(all: &[SatelliteMode], movers: &[MassMover], total_mass: f64) -> Self {
        let n = all.len();
        Self {
            names: all.iter().map(|m| m.name.clone()).collect(),
            spin: all.iter().map(|m| m.angular_momentum.z).collect(),
            transverse: all
                .iter()
                .map(|m| {
                    movers
                        .iter()
                        .map(|mv| (mv.first_moment_rate.dot(&m.momentum) / total_mass).abs())
                        .fold(
                            m.angular_momentum.x.abs().max(m.angular_momentum.y.abs()),
                            f64::max,
                        )
                })
                .collect(),
            modal: DMatrix::from_fn(n, n, |i, j| {
                -all[i].momentum.dot(&all[j].momentum) / total_mass
            }),
            modal_mass: all.iter().map(|m| m.modal_mass).collect(),
        }
    }
}

/// Classifies modes (transverse / uncoupled / spin) and checks the balance conditions: a mode
/// coupled both to the spin axis and to a transverse coordinate, or a spin-subsystem mode
/// sharing mass-centre motion with a transverse mode, is [`StabilityError::NotDecoupled`].
/// Couplings below 1e-12 of the largest (of the modal masses for `modal`) count as zero.
pub(crate) fn classify(c: &ModalCouplings) -> Result<(ModalDecoupling, Vec<bool>), StabilityError> {
    let scale = c
        .spin
        .iter()
        .chain(&c.transverse)
        .fold(0.0, |s: f64, v| s.max(v.abs()))
        .max(1e-300);
    let scale_m = c
        .modal_mass
        .iter()
        .fold(0.0, |s: f64, v| s.max(v.abs()))
        .max(1e-300);
    let spin: Vec<bool> = c
        .spin
        .iter()
        .map(|v| v.abs() > COUPLING_TOL * scale)
        .collect();
    let transverse: Vec<bool> = c
        .transverse
        .iter()
        .map(|v| *v > COUPLING_TOL * scale)
        .collect();
    let mut d = ModalDecoupling {
        transverse: Vec::new(),
        uncoupled: Vec::new(),
        spin: Vec::new(),
    };
    let mut keep = Vec::with_capacity(c.names.len());
    for (i, name) in c.names.iter().enumerate() {
        if spin[i] && transverse[i] {
            return Err(StabilityError::NotDecoupled {
                term: format!("M[alpha3,{name}] with transverse coupling"),
                value: c.spin[i],
            });
        }
        if spin[i] {
            // A spin-subsystem mode must not share mass-centre motion with a transverse one.
            if let Some(o) = (0..c.names.len()).find(|&o| {
                o != i && transverse[o] && c.modal[(i, o)].abs() > COUPLING_TOL * scale_m
            }) {
                return Err(StabilityError::NotDecoupled {
                    term: format!("M[{name},{}] (mass-centre motion shared)", c.names[o]),
                    value: c.modal[(i, o)],
                });
            }
            d.spin.push(name.clone());
            keep.push(false);
        } else if transverse[i] {
            d.transverse.push(name.clone());
            keep.push(true);
        } else {
            d.uncoupled.push(name.clone());
            keep.push(true);
        }
    }
    Ok((d, keep))
}

/// Resolves a configuration with a flexible array: the synced satellite and its model.
///
/// # Errors
/// Configuration, modes or model failures.
pub fn flexible_model(
    cfg: &SatelliteConfig,
    flex: &FlexibleConfig,
) -> Result<FlexibleModel, StabilityError> {
    let modes = ArrayModes::new(flex)?;
    let synced = synced_config(cfg, &modes.array);
    let sat = Satellite::new(&synced)?;
    FlexibleModel::build(
        &synced,
        &sat,
        &modes,
        &flex.wing_damping_ratios(&modes.wing),
    )
}

/// Eigen-analysis with the flexible array (the rigid analysis when `flex.enabled` is false).
///
/// # Errors
/// Configuration, modes, model, reduction or eigen failures.
pub fn analyze_flexible(
    cfg: &SatelliteConfig,
    flex: &FlexibleConfig,
) -> Result<EigenReport, StabilityError> {
    if !flex.enabled {
        let sat = Satellite::new(cfg)?;
        let model = crate::reference::rigid_model(&sat)?;
        return analyze_model(&sat, &model, cfg, Solver::Auto);
    }
    let fm = flexible_model(cfg, flex)?;
    analyze_model(&fm.satellite, &fm.model, cfg, Solver::Auto)
}

/// [`ArrayModes::new`] through a small process-wide cache (mode shapes are computed once per
/// distinct array and mode counts; repeated analyses along a sweep reuse them).
///
/// # Errors
/// As [`ArrayModes::new`].
pub fn cached_modes(flex: &FlexibleConfig) -> Result<ArrayModes, StabilityError> {
    use std::sync::Mutex;
    static CACHE: Mutex<Vec<ArrayModes>> = Mutex::new(Vec::new());
    let array = flex.array_config()?;
    if let Ok(c) = CACHE.lock()
        && let Some(m) = c
            .iter()
            .find(|m| m.array == array && m.counts == flex.modes)
    {
        return Ok(m.clone());
    }
    let m = ArrayModes::new(flex)?;
    if let Ok(mut c) = CACHE.lock() {
        if c.len() >= 16 {
            c.remove(0);
        }
        c.push(m.clone());
    }
    Ok(m)
}

/// The transverse model of a satellite resolved from `cfg`: hybrid-coordinate when
/// `cfg.flexible.enabled` (rigid wings must then be synced, as [`model_for`] does), else rigid.
///
/// # Errors
/// Modes or model failures.
pub fn model_of(cfg: &SatelliteConfig, sat: &Satellite) -> Result<MatrixModel, StabilityError> {
    if cfg.flexible.enabled {
        let modes = cached_modes(&cfg.flexible)?;
        let zeta = cfg.flexible.wing_damping_ratios(&modes.wing);
        Ok(FlexibleModel::build(cfg, sat, &modes, &zeta)?.model)
    } else {
        crate::reference::rigid_model(sat)
    }
}

/// The resolved satellite and its transverse model for a configuration: the hybrid-coordinate
/// model when `cfg.flexible.enabled`, else the rigid model of [`crate::reference`]. The entry
/// point for commands that take a configuration.
///
/// # Errors
/// Configuration, modes or model failures.
pub fn model_for(cfg: &SatelliteConfig) -> Result<(Satellite, MatrixModel), StabilityError> {
    if cfg.flexible.enabled {
        let modes = cached_modes(&cfg.flexible)?;
        let synced = synced_config(cfg, &modes.array);
        let sat = Satellite::new(&synced)?;
        let zeta = cfg.flexible.wing_damping_ratios(&modes.wing);
        let model = FlexibleModel::build(&synced, &sat, &modes, &zeta)?.model;
        Ok((sat, model))
    } else {
        let sat = Satellite::new(cfg)?;
        let model = crate::reference::rigid_model(&sat)?;
        Ok((sat, model))
    }
}

/// The configuration as the models see it: with `flexible.enabled`, the rigid wings synced to
/// the flexible array ([`synced_config`]); otherwise unchanged.
///
/// # Errors
/// An invalid flexible section.
pub fn prepared(cfg: &SatelliteConfig) -> Result<SatelliteConfig, StabilityError> {
    if cfg.flexible.enabled {
        Ok(synced_config(cfg, &cfg.flexible.array_config()?))
    } else {
        Ok(cfg.clone())
    }
}

//! Modal data files of a cantilevered appendage: how an appendage given by a finite-element
//! model or a spreadsheet enters Nutate as `nutate_core::ModalData` (Likins' hybrid
//! coordinates: rigid mass properties about the mount, fixed-base modes with their modal
//! masses and momentum and angular-momentum coefficients P_i, H_i, and the spin integrals
//! E_i, F_ij).
//!
//! * [`json`] — the JSON document `{"schema": "nutate/modal/1", "units", "appendage"}`,
//!   read strictly, written so that a round trip is bit-exact;
//! * [`modal_csv`] — the same data as one CSV file with `[rigid]` and `[modes]` sections;
//! * [`NodeTable`] — a generic node/shape table (lumped masses and rotary inertias, mode
//!   shapes at the nodes) from which [`NodeTable::modal_data`] computes every integral;
//! * [`residual`] — the residual flexibility (static correction) of truncated modes as at
//!   most six extra modes appended to the kept ones;
//! * [`sum_rules`] — the effective-mass sum rules Σ P Pᵀ/m_i ≼ m𝟙, Σ H Hᵀ/m_i ≼ J_mount and
//!   the effective-mass fractions of the retained modes ([`SumRuleReport`]);
//! * [`load`] / [`load_with`] — read any of the three forms from a path and check it: the
//!   entry point of a spacecraft description's `modal` appendage.
//!
//! The formats, field by field with units, the formulas and the validation record are in
//! `docs/modal.md`.
//!
//! ```
//! use nutate_modal::{NodeTable, Reduction, check};
//!
//! // One 2 kg point mass at 1 m along x from the mount, with its three modes: a complete
//! // set of this one-node model, so it carries all of the mass and the inertia about the
//! // mount (J_yy = J_zz = 2 kg m², J_xx = 0).
//! let table = "\
//! [nodes]
//! id,x_m,y_m,z_m,mass_kg
//! tip,1.0,0,0,2.0
//! [frequencies]
//! mode,frequency_hz
//! axial,40
//! lateral,2
//! bending,1
//! [shapes]
//! mode,node,dx_m,dy_m,dz_m
//! axial,tip,1,0,0
//! lateral,tip,0,1,0
//! bending,tip,0,0,1
//! ";
//! let data = NodeTable::from_csv(table, "example")?.modal_data("example", Reduction::default())?;
//! assert_eq!(data.modes[2].angular_momentum.y, -2.0); // H = m r × φ
//! let report = check(&data, "boom")?;
//! assert!(report.translation_fraction.iter().all(|f| (f - 1.0).abs() < 1e-15));
//! assert_eq!(report.rotation_fraction[0], None); // J_xx = 0: no fraction to give
//! assert!((report.rotation_fraction[2].unwrap() - 1.0).abs() < 1e-15);
//! # Ok::<(), nutate_modal::ModalFileError>(())
//! ```

mod csv;
mod error;
mod files;
mod integrals;
pub mod json;
pub mod modal_csv;
mod node_table;
pub mod residual;
pub mod sum_rules;

pub use error::{ModalFileError, SumRule};
pub use files::{
    Format, LoadedAppendage, WriteFormat, check, load, load_with, parse, to_text, write,
};
pub use integrals::Reduction;
pub use node_table::{Node, NodeMode, NodeTable};
pub use residual::{RANK_TOL, ResidualFlexibility, residual_flexibility, retained_modes};
pub use sum_rules::{ModeEffectiveMass, SUM_RULE_TOL, SumRuleReport};

//! Damping models of the dual-spin satellite: platform nutation damper, rotor fuel, appendage.
//!
//! (Scaffold: the crate's own issue fills this in.)
//!
//! ```
//! assert_eq!(1 + 1, 2);
//! ```

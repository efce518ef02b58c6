//! From kinetic and potential energy to labelled linear equations of motion.
//!
//! (Scaffold: the crate's own issue fills this in.)
//!
//! ```
//! assert_eq!(1 + 1, 2);
//! ```

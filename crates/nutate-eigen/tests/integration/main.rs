//! The integration tests of `nutate-eigen`, one binary (one link of the dependencies instead of
//! one per file).

mod closed_forms;
mod common;
mod large;
mod lu;
mod properties;
mod reducible;

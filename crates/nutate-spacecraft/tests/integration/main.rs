//! The integration tests of `nutate-spacecraft`, one binary (one link of the dependencies instead of
//! one per file).

mod assembly;
mod flexible_assembly;
mod hybrid;
mod tank;

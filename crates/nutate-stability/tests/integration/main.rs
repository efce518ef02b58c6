//! The integration tests of `nutate-stability`, one binary (one link of the dependencies instead of
//! one per file).

mod analysis;
mod flexible_invariants;
mod residual;
mod rigid_claims;
mod vehicle;
mod vehicle_invariants;

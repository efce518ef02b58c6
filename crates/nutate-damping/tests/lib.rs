//! Integration tests of nutate-damping: parameters, fuel and pendulum models, closed-form
//! damper theory, energy sinks, dissipated power, and the Lagrange-builder components.

mod cases;
mod common;

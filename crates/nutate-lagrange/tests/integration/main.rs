//! The integration tests of `nutate-lagrange`, one binary (one link of the dependencies instead of
//! one per file).

mod closed_forms;
mod common;
mod example_model;
mod prescribed_and_appendage;
mod reuse;
mod second_method;
mod second_method_fuel;
mod series_and_errors;
mod spinning_appendage;

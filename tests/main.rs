//! The command line's integration tests, one binary (one link of the whole dependency tree
//! instead of one per file). `report_current` stays a binary of its own: the README and the
//! generated report name it (`NUTATE_BLESS=1 cargo test --test report_current`).

mod cli_config;
mod cli_flexible;
mod cli_hardening;
mod cli_interrupt;
mod cli_modes;
mod cli_od;
mod cli_simulate;
mod cli_vehicle;
mod common;
mod config_fuzz;
mod json_schema;
mod reproduce;

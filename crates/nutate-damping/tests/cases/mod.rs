//! The test modules (kept below `tests/` in a directory so that cargo builds one binary).

mod builder;
mod config;
mod energy;
mod fuel;
mod power;
mod tuned;

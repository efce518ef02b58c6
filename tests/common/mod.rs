//! Helpers shared by the command-line integration tests: run the `nutate` binary, read its
//! JSON answer.

#![allow(dead_code)]

use std::process::{Command, Output};

/// Runs the `nutate` binary built for this test with `args`.
pub fn nutate(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_nutate"))
        .args(args)
        .output()
        .expect("the nutate binary runs")
}

/// The JSON on stdout of a successful run (fails the test with stderr otherwise).
pub fn json(o: &Output) -> serde_json::Value {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("JSON on stdout")
}

/// stderr as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// stdout as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

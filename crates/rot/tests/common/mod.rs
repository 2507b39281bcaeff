//! Helpers shared by the end-to-end tests: run the `rot` binary as a user would.
#![allow(dead_code)]

use std::io::Write;
use std::path::Path;
use std::process::{Command, Output, Stdio};

/// Runs `rot ARGS` with `stdin` as its standard input, in the current directory.
pub fn rot(args: &[&str], stdin: &str) -> Output {
    rot_in(&std::env::current_dir().unwrap(), args, stdin)
}

/// Runs `rot ARGS` with raw bytes (perhaps not UTF-8) as its standard input.
pub fn rot_bytes(args: &[&str], stdin: &[u8]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_rot"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("rot runs");
    let _ = child.stdin.take().unwrap().write_all(stdin);
    child.wait_with_output().unwrap()
}

/// Runs `rot ARGS` in `dir`.
pub fn rot_in(dir: &Path, args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_rot"))
        .current_dir(dir)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("rot runs");
    // A run that fails before reading stdin closes it: that broken pipe is not a failure.
    let _ = child.stdin.take().unwrap().write_all(stdin.as_bytes());
    child.wait_with_output().unwrap()
}

/// Standard output as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

/// Standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

/// The numbers of one output line (space- or comma-separated).
pub fn numbers(line: &str) -> Vec<f64> {
    line.split([' ', ',']).map(|t| t.parse().unwrap()).collect()
}

/// The numbers of every output line.
pub fn rows(s: &str) -> Vec<Vec<f64>> {
    s.lines().map(numbers).collect()
}

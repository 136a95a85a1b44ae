//! Helpers shared by the binary's end-to-end tests.
#![allow(dead_code)] // each test file uses its own subset
use std::path::PathBuf;
use std::process::{Command, Output};

/// Runs the `cnrrt` binary with `args`.
pub fn cnrrt(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cnrrt"))
        .args(args)
        .output()
        .expect("the cnrrt binary runs")
}

/// A fresh folder for one test's files.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cnrrt-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The error contract of docs/conventions.md ("The command-line contract"): non-zero exit,
/// exactly one line on stderr, starting `error: ` and containing every needle, nothing on
/// stdout, and no panic.
#[track_caller]
pub fn assert_fails(out: &Output, needles: &[&str]) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "expected failure, stderr: {stderr}");
    assert_eq!(stderr.lines().count(), 1, "one line expected: {stderr:?}");
    assert!(stderr.starts_with("error: "), "{stderr:?}");
    for needle in needles {
        assert!(stderr.contains(needle), "{needle:?} not in {stderr:?}");
    }
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(
        out.stdout.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
}

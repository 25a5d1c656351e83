//! What the end-to-end tests share: the built binary, feeding it standard
//! input, and scratch directories.

#![allow(dead_code)] // each test file uses its own part

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

/// The built `afala` binary.
pub fn afala() -> Command {
    Command::new(env!("CARGO_BIN_EXE_afala"))
}

/// Runs `cmd` with `stdin` as its standard input (empty when `None`),
/// capturing both outputs.
pub fn run(cmd: &mut Command, stdin: Option<&[u8]>) -> Output {
    let mut child = cmd
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("afala runs");
    {
        let mut input = child.stdin.take().expect("piped stdin");
        if let Some(bytes) = stdin {
            input.write_all(bytes).expect("stdin accepts the input");
        }
    }
    child.wait_with_output().expect("afala finishes")
}

/// A fresh scratch directory for this test process.
pub fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("afala-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir is writable");
    d
}

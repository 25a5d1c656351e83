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
            // A command that refuses its arguments exits before it reads:
            // then the pipe is closed, and its status says why.
            match input.write_all(bytes) {
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {}
                r => r.expect("stdin accepts the input"),
            }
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

/// The CSV without its `method_seconds` column (wall time, not a result).
pub fn without_timing(csv: &str) -> String {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let keep: Vec<bool> = header.iter().map(|h| *h != "method_seconds").collect();
    let mut out = String::new();
    for line in std::iter::once(header.join(",")).chain(lines.map(str::to_owned)) {
        let cells: Vec<&str> = line.split(',').collect();
        let kept: Vec<&str> = cells
            .iter()
            .zip(keep.iter().chain(std::iter::repeat(&true)))
            .filter_map(|(c, k)| k.then_some(*c))
            .collect();
        out.push_str(&kept.join(","));
        out.push('\n');
    }
    out
}

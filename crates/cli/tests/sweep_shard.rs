//! End-to-end test of `afala sweep --shard K/N` and `afala sweep merge`:
//! the merged CSV and charts are those of an unsharded run.

use std::path::Path;

mod common;
use common::{tmp, without_timing};

/// Runs the binary, which must succeed.
fn afala(args: &[&str]) {
    let out = common::afala().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "afala {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

fn untimed_csv(path: &Path) -> String {
    without_timing(&std::fs::read_to_string(path).unwrap())
}

#[test]
fn merged_shards_write_the_single_run_csv_and_charts() {
    let common = [
        "--figure",
        "7",
        "--instances",
        "3",
        "--seed",
        "5",
        "--methods",
        "afala,tla",
    ];
    let single = tmp("single");
    let s = single.to_str().unwrap();
    afala(&[&["sweep"][..], &common, &["--out", s]].concat());
    let parts = tmp("parts");
    let p = parts.to_str().unwrap();
    for k in ["2/3", "0/3", "1/3"] {
        afala(&[&["sweep"][..], &common, &["--shard", k, "--out", p]].concat());
    }
    assert!(
        !parts.join("fig7.csv").exists(),
        "a shard writes only its partial"
    );
    let files: Vec<String> = (0..3)
        .map(|k| {
            parts
                .join(format!("fig7.shard-{k}-of-3.json"))
                .display()
                .to_string()
        })
        .collect();
    let merged = tmp("merged");
    let m = merged.to_str().unwrap();
    let mut args = vec!["sweep", "merge", "--out", m];
    args.extend(files.iter().rev().map(String::as_str));
    afala(&args);
    assert_eq!(
        untimed_csv(&merged.join("fig7.csv")),
        untimed_csv(&single.join("fig7.csv"))
    );
    for q in ["fraction", "mean_error", "flips", "gross"] {
        let name = format!("fig7_{q}.svg");
        assert!(
            std::fs::read(merged.join(&name)).unwrap()
                == std::fs::read(single.join(&name)).unwrap(),
            "{name} differs"
        );
    }
    for d in [single, parts, merged] {
        std::fs::remove_dir_all(d).unwrap();
    }
}

#[test]
fn merge_refuses_an_incomplete_set() {
    let parts = tmp("incomplete");
    let p = parts.to_str().unwrap();
    afala(&[
        "sweep",
        "--figure",
        "7",
        "--instances",
        "1",
        "--methods",
        "tla",
        "--shard",
        "0/2",
        "--out",
        p,
    ]);
    let out = common::afala()
        .args(["sweep", "merge", "--out", p])
        .arg(parts.join("fig7.shard-0-of-2.json"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("missing shard(s) [1] of 2"));
    assert!(!parts.join("fig7.csv").exists());
    std::fs::remove_dir_all(parts).unwrap();
}

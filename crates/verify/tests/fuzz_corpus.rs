//! The committed fuzz seed corpus (`fuzz/corpus/<target>/seed-*`) and any
//! minimized findings (`fuzz/regressions/<target>/*`), run through the same
//! harnesses as the cargo-fuzz targets, so CI exercises them on stable.

use std::path::PathBuf;

use afala_verify::harness;

fn run(target: &str, f: fn(&[u8])) {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fuzz");
    let mut count = 0;
    for dir in ["corpus", "regressions"] {
        let Ok(entries) = std::fs::read_dir(root.join(dir).join(target)) else {
            continue;
        };
        let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
        paths.sort();
        for path in paths {
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            if dir == "corpus" && !name.starts_with("seed-") {
                continue; // local fuzzing output, not committed
            }
            let data = std::fs::read(&path).unwrap();
            let result = std::panic::catch_unwind(|| f(&data));
            assert!(result.is_ok(), "{target}: {} fails", path.display());
            count += 1;
        }
    }
    assert!(count > 0, "no corpus for {target}");
}

#[test]
fn check_line_corpus() {
    run("check_line", harness::check_line);
}

#[test]
fn region_bounds_corpus() {
    run("region_bounds", harness::region_bounds);
}

#[test]
fn network_corpus() {
    run("network", harness::network);
}

#[test]
fn joint_check_corpus() {
    run("joint_check", afala_verify::joint_harness::joint_check);
}

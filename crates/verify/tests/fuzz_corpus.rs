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

/// The seeds of the interval and altitude forms of the input reach the
/// localizer: their
/// networks are accepted, carry per-edge intervals, and localize nodes
/// beyond the initial triangle, so the fuzzer starts from inputs that
/// exercise the interval path and not only its rejections.
#[test]
fn interval_seeds_reach_the_localizer() {
    use afala_core::methods::{InitialTriangle, TriangleChoice};
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/corpus/network");
    for seed in [
        "seed-error-model",
        "seed-structured-bounds",
        "seed-altitudes",
        "seed-structured-altitudes",
    ] {
        let data = std::fs::read(root.join(seed)).unwrap();
        let (net, _) = harness::network_input(&data).unwrap_or_else(|| panic!("{seed} rejected"));
        assert!(net.has_edge_bounds(), "{seed}: no per-edge interval");
        let initial = InitialTriangle::Choose {
            choice: TriangleChoice::Random,
            seed: 1,
            range: None,
        };
        let loc = afala_estimate::localizer(Default::default())
            .localize_from(&net, initial)
            .unwrap_or_else(|e| panic!("{seed}: {e}"));
        let placed = loc.estimates.iter().flatten().count();
        assert!(placed > 3, "{seed}: only {placed} nodes placed");
    }
}

#[test]
fn joint_check_corpus() {
    run("joint_check", afala_verify::joint_harness::joint_check);
}

#[test]
fn patch_check_corpus() {
    run("patch_check", afala_verify::patch_harness::patch_check);
}

#[test]
fn faulty_network_corpus() {
    run(
        "faulty_network",
        afala_verify::fault_harness::faulty_network,
    );
}

#[test]
fn epoch_stream_corpus() {
    run("epoch_stream", |data| {
        afala_verify::trajectory_harness::epoch_stream(data);
    });
}

/// The seeds of the in-bound mode reach the localizer: their streams decide
/// sides beyond the initial triangle, so the fuzzer starts from streams
/// that are tracked and judged, not only rejected (the arbitrary seeds
/// exercise the rejections).
#[test]
fn epoch_stream_seeds_reach_the_localizer() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/corpus/epoch_stream");
    for seed in [
        "seed-bounded-global",
        "seed-bounded-per-node",
        "seed-bounded-unknown",
        "seed-bounded-per-node-unknown",
    ] {
        let data = std::fs::read(root.join(seed)).unwrap();
        let decided = afala_verify::trajectory_harness::epoch_stream(&data);
        assert!(decided > 0, "{seed}: no side decided");
    }
}

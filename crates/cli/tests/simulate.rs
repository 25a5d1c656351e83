//! End-to-end tests of `afala simulate` and `afala sweep`, running the built
//! binary.

mod common;
use common::{afala, tmp};

fn simulate(extra: &[&str]) -> serde_json::Value {
    simulate_with(
        &[
            "--nodes", "60", "--radius", "30", "--delta", "0.2", "--seed", "3",
        ],
        extra,
    )
}

/// `afala simulate` with `args` and then `extra`: its JSON, after checking
/// it succeeded and wrote its summary line.
fn simulate_with(args: &[&str], extra: &[&str]) -> serde_json::Value {
    let out = afala()
        .arg("simulate")
        .args(args)
        .args(extra)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(!out.stderr.is_empty(), "a one-line summary goes to stderr");
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn simulate_writes_the_documented_json() {
    for method in ["afala", "afala-grid", "tla", "sela", "robust-quad"] {
        let v = simulate(&["--method", method]);
        let nodes = v["nodes"].as_array().unwrap();
        assert_eq!(nodes.len(), 60);
        assert_eq!(v["params"]["method"], method);
        assert_eq!(v["params"]["nodes"], 60);
        for (i, n) in nodes.iter().enumerate() {
            assert_eq!(n["id"], i);
            assert_eq!(n["truth"].as_array().unwrap().len(), 2);
            assert!(n["estimate"].is_null() || n["estimate"].as_array().unwrap().len() == 2);
            assert!(n["reference"].is_null() || n["reference"].as_array().unwrap().len() == 3);
        }
        let m = &v["metrics"];
        let k = m["localized"].as_u64().unwrap();
        let located = nodes.iter().filter(|n| !n["estimate"].is_null()).count() as u64;
        assert_eq!(k, located);
        assert!((m["fraction"].as_f64().unwrap() - k as f64 / 60.0).abs() < 1e-12);
        assert!(m["flips"].is_u64());
        if method == "afala" {
            assert_eq!(m["flips"], 0);
        }
        // The initial triangle is in the truth frame: estimates near truth.
        for i in v["params"]["initial"].as_array().unwrap() {
            let n = &nodes[i.as_u64().unwrap() as usize];
            let (t, e) = (&n["truth"], &n["estimate"]);
            let d = (t[0].as_f64().unwrap() - e[0].as_f64().unwrap())
                .hypot(t[1].as_f64().unwrap() - e[1].as_f64().unwrap());
            assert!(d < 1.0, "{method}: initial node {i} off by {d}");
            assert!(n["reference"].is_null());
        }
    }
}

#[test]
fn simulate_is_reproducible_and_plots() {
    let a = simulate(&["--method", "tla"]);
    let b = simulate(&["--method", "tla"]);
    assert_eq!(a, b);
    let dir = tmp("plot");
    let svg = dir.join("net.svg");
    let json = dir.join("out.json");
    let out = afala()
        .args([
            "simulate",
            "--nodes",
            "50",
            "--radius",
            "30",
            "--delta",
            "0.5",
            "--triangle",
            "random",
            "--dmax",
            "0.2",
        ])
        .args([
            "--json",
            json.to_str().unwrap(),
            "--plot",
            svg.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stdout.is_empty());
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert!((v["params"]["eps"].as_f64().unwrap() - 0.7).abs() < 1e-12);
    assert!(
        std::fs::read_to_string(&svg)
            .unwrap()
            .contains("initial triangle")
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn simulate_refuses_bad_input() {
    let out = afala()
        .args([
            "simulate", "--nodes", "10", "--radius", "-3", "--delta", "0.2",
        ])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("radius"));
    let out = afala()
        .args([
            "simulate", "--nodes", "10", "--radius", "3", "--delta", "0.2", "--method", "magic",
        ])
        .output()
        .unwrap();
    assert!(!out.status.success());
}

/// `--initial-triangles`: recorded, at least 1, and on a network where the
/// paper's triangle stalls further triangles localize
/// more, still without a flip (seed 20: 6 nodes from the paper's
/// triangle, 51 with eight).
/// `--no-patch` and `--joint` reach `afala`: on a sparse, noisy network
/// the patch decides nodes the search alone leaves, the report says
/// which options were not the defaults, and nothing flips either way.
#[test]
fn simulate_turns_the_patch_and_the_joint_criterion_off() {
    let run = |extra: &[&str]| {
        simulate_with(
            &[
                "--nodes", "100", "--radius", "20", "--delta", "2", "--seed", "4",
            ],
            extra,
        )
    };
    let (default, no_patch, off) = (
        run(&[]),
        run(&["--no-patch"]),
        run(&["--joint=off", "--no-patch"]),
    );
    let localized = |v: &serde_json::Value| v["metrics"]["localized"].as_u64().unwrap();
    assert!(
        localized(&default) > localized(&no_patch),
        "{} vs {}",
        localized(&default),
        localized(&no_patch)
    );
    assert!(default["params"].get("patch").is_none() && default["params"].get("joint").is_none());
    assert_eq!(no_patch["params"]["patch"], false);
    assert_eq!(off["params"]["joint"], "off");
    for v in [&default, &no_patch, &off] {
        assert_eq!(v["metrics"]["flips"], 0);
    }
}

#[test]
fn simulate_tries_further_initial_triangles() {
    let run = |k: &str| {
        simulate_with(
            &[
                "--nodes", "100", "--radius", "20", "--delta", "3", "--seed", "20",
            ],
            &["--initial-triangles", k],
        )
    };
    let (one, eight) = (run("1"), run("8"));
    assert_eq!(one["params"]["initial_triangles"], 1);
    assert_eq!(eight["params"]["initial_triangles"], 8);
    let localized = |v: &serde_json::Value| v["metrics"]["localized"].as_u64().unwrap();
    assert!(
        localized(&eight) > localized(&one),
        "{} vs {}",
        localized(&eight),
        localized(&one)
    );
    assert_eq!(eight["metrics"]["flips"], 0);
    let out = afala()
        .args([
            "simulate",
            "--nodes",
            "10",
            "--radius",
            "30",
            "--delta",
            "0.2",
            "--initial-triangles",
            "0",
        ])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--initial-triangles"));
}

/// A CI-sized Fig. 6: two instances per point, every method.
#[test]
fn sweep_ci_sized_fig6() {
    let dir = tmp("sweep");
    let out = afala()
        .args([
            "sweep",
            "--figure",
            "6",
            "--instances",
            "2",
            "--seed",
            "5",
            "--out",
            dir.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = std::fs::read_to_string(dir.join("fig6.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 27 * 5);
    for r in &rows {
        if r[col("method")] == "afala" {
            assert_eq!(r[col("flips")], "0", "afala flipped: {r:?}");
        }
        let f: f64 = r[col("fraction")].parse().unwrap();
        assert!((0.0..=1.0).contains(&f));
    }
    for q in ["fraction", "mean_error", "flips", "gross"] {
        assert!(dir.join(format!("fig6_{q}.svg")).exists(), "{q}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// The ranging flags: reported in `params`, heights per node, the bound
/// absent with its reason under NLOS, no flips; bad values name the flag.
#[test]
fn simulate_with_realistic_ranging() {
    let v = simulate(&[
        "--radius-min",
        "20",
        "--error-model",
        "affine:0.1,0.01",
        "--nlos-fraction",
        "0.2",
        "--nlos-bias",
        "1",
        "--altitude-spread",
        "8",
        "--altitude-eps",
        "0.3",
    ]);
    let p = &v["params"];
    assert_eq!(p["radius_min"], 20.0);
    assert_eq!(p["ranging"]["law"]["affine"]["b"], 0.01);
    assert_eq!(p["ranging"]["altitude"]["eps"], 0.3);
    assert!(v["nodes"][0]["height"].as_f64().unwrap() <= 8.0);
    assert_eq!(v["metrics"]["flips"], 0);
    assert_eq!(v["metrics"]["crlb_absent"], "altitudes");
    let nlos = simulate(&["--nlos-fraction", "0.2", "--nlos-bias", "1"]);
    assert_eq!(nlos["metrics"]["crlb_absent"], "biased_errors");
    let affine = simulate(&["--error-model", "affine:0.1,0.01"]);
    assert!(affine["metrics"]["crlb"].as_f64().is_some());
    for (flags, needle) in [
        (vec!["--error-model", "affine:0.1"], "affine:A,B"),
        (vec!["--error-model", "affine:0.1,1.5"], "error-model b"),
        (vec!["--nlos-fraction", "2"], "nlos-fraction"),
        (vec!["--radius-min", "40"], "radius-min"),
        (
            vec!["--altitude-spread", "5", "--altitude-eps=-1"],
            "altitude-eps",
        ),
    ] {
        let out = afala()
            .args([
                "simulate", "--nodes", "30", "--radius", "30", "--delta", "0.2",
            ])
            .args(&flags)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{flags:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{flags:?}: {err}");
    }
}

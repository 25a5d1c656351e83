//! End-to-end tests of `afala localize`, running the built binary: the
//! documented JSON, provenance that deserializes into the library's type and
//! re-checks, and bad input rejected with a message naming the item.

use std::path::Path;

mod common;
use common::{afala, run};

use afala_core::provenance::Provenance;

fn localize(input: &str, extra: &[&str]) -> std::process::Output {
    run(
        afala()
            .args(["localize", "--input", "-", "--json", "-"])
            .args(extra),
        Some(input.as_bytes()),
    )
}

fn example() -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/network.json");
    std::fs::read_to_string(path).unwrap()
}

#[test]
fn every_provenance_is_the_library_type_and_rechecks() {
    let out = localize(&example(), &[]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let nodes = v["nodes"].as_array().unwrap();
    let n = v["params"]["nodes"].as_u64().unwrap() as usize;
    assert_eq!(nodes.len(), n);
    let mut decided = 0;
    for node in nodes {
        let prov = &node["provenance"];
        if prov.is_null() {
            assert!(node["initial"].as_bool().unwrap() || !node["unlocalized_reason"].is_null());
            continue;
        }
        let p: Provenance = serde_json::from_value(prov.clone()).unwrap();
        assert!(p.recheck().unwrap(), "node {}: {p:?}", node["id"]);
        assert_eq!(node["reference"], serde_json::json!(p.reference));
        assert!(!node["estimate"].is_null());
        decided += 1;
    }
    assert!(decided > 0);
    assert_eq!(
        v["metrics"]["localized"].as_u64().unwrap() as usize,
        nodes.iter().filter(|x| !x["estimate"].is_null()).count()
    );
}

#[test]
fn bad_input_names_the_item() {
    for (input, needle) in [
        (
            r#"{"nodes":3,"eps":0.1,"edges":[{"a":0,"b":0,"distance":1}]}"#,
            "self",
        ),
        (
            r#"{"nodes":3,"eps":0.1,"edges":[{"a":0,"b":7,"distance":1}]}"#,
            "7",
        ),
        (
            r#"{"nodes":3,"eps":0.1,"edges":[{"a":0,"b":1,"distance":-1}]}"#,
            "-1",
        ),
        (r#"{"nodes":3,"eps":-0.1,"edges":[]}"#, "eps"),
        ("not json", "not a network JSON"),
    ] {
        let out = localize(input, &[]);
        assert_eq!(out.status.code(), Some(2), "{input}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{input}: {err}");
    }
    // A network too sparse for any triangle is an error, not a panic.
    let out = localize(
        r#"{"nodes":3,"eps":0.1,"edges":[{"a":0,"b":1,"distance":5}]}"#,
        &[],
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("triangle"));
}

/// `"ranges"` and `"altitudes"` are accepted (a 2.5-D network of exact 3-D
/// readings localizes without flips), and their bad values name the item.
#[test]
fn ranges_and_altitudes_are_accepted_and_checked() {
    // A 4×4 grid of spacing 6 at heights alternating 0 and 3.
    let pos: Vec<[f64; 3]> = (0..16)
        .map(|k| {
            [
                6.0 * (k % 4) as f64,
                6.0 * (k / 4) as f64,
                3.0 * (k % 2) as f64,
            ]
        })
        .collect();
    let mut edges = Vec::new();
    for a in 0..16 {
        for b in a + 1..16 {
            let d = ((pos[a][0] - pos[b][0]).powi(2)
                + (pos[a][1] - pos[b][1]).powi(2)
                + (pos[a][2] - pos[b][2]).powi(2))
            .sqrt();
            if d <= 13.0 {
                edges.push(format!(r#"{{"a":{a},"b":{b},"distance":{d}}}"#));
            }
        }
    }
    let alts: Vec<String> = pos
        .iter()
        .map(|p| format!(r#"{{"h":{},"eps":0.1}}"#, p[2]))
        .collect();
    let net = |alts: &str| {
        format!(
            r#"{{"nodes":16,"eps":0.05,"ranges":[{}],"altitudes":[{alts}],"edges":[{}]}}"#,
            vec!["13.0"; 16].join(","),
            edges.join(",")
        )
    };
    // The grid has no triangle of the special rule (sides > 4/5 range).
    let out = localize(&net(&alts.join(",")), &["--triangle", "random"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["metrics"]["localized"].as_u64().unwrap() >= 10);
    let mut bad = alts.clone();
    bad[5] = r#"{"h":0,"eps":-1}"#.to_string();
    for (input, needle) in [
        (net(&bad.join(",")), "node 5"),
        (net(&alts[..15].join(",")), "altitudes has 15 entries"),
        (
            r#"{"nodes":2,"eps":0.1,"altitudes":[{"h":0,"eps":0.1},{"h":9,"eps":0.1}],"edges":[{"a":0,"b":1,"distance":5}]}"#.to_string(),
            "edge 0-1",
        ),
        (
            r#"{"nodes":2,"eps":0.1,"edges":[{"a":0,"b":1,"distance":5,"interval":[6,4]}]}"#.to_string(),
            "lower end exceeds",
        ),
    ] {
        let out = localize(&input, &[]);
        assert_eq!(out.status.code(), Some(2), "{input}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{needle}: {err}");
    }
}

/// `--joint` takes `off`, `kept` (the default) or `every` (also bare);
/// `kept` localizes no fewer nodes than `off` (its joint run replaces the
/// kept run only when it localizes more), and a bad mode is refused with
/// the accepted ones named.
#[test]
fn joint_modes_are_accepted_and_a_bad_one_is_named() {
    let localized = |extra: &[&str]| {
        let out = localize(&example(), extra);
        assert!(
            out.status.success(),
            "{extra:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        v["metrics"]["localized"].as_u64().unwrap()
    };
    let off = localized(&["--joint=off"]);
    let kept = localized(&[]);
    assert_eq!(kept, localized(&["--joint=kept"]));
    let every = localized(&["--joint"]);
    assert_eq!(every, localized(&["--joint=every"]));
    assert!(off <= kept, "{off} {kept}");
    assert!(every > 3);
    // Without the patch no decision carries theorem 4.
    let out = localize(&example(), &["--no-patch"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let nodes = v["nodes"].as_array().unwrap();
    assert!(nodes.iter().all(|n| n["provenance"]["theorem"] != 4));
    assert!(v["metrics"]["localized"].as_u64().unwrap() > 3);
    // The mode is refused before the input is read: no stdin to write.
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/network.json");
    let out = run(
        afala()
            .args(["localize", "--joint=sometimes", "--input"])
            .arg(&path),
        None,
    );
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("expected off, kept or every"), "{err}");
}

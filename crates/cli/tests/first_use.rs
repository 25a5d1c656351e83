//! What new users met first, end to end: numbers in messages are short, a
//! distance beyond the input limit is named at once, an error model
//! replaces `"eps"`, and `--plot` draws the simulator's picture.

use std::path::Path;

mod common;
use common::{afala, run, tmp};

fn example() -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/network.json");
    std::fs::read_to_string(path).unwrap()
}

#[test]
fn check_echoes_a_huge_value_in_a_few_characters() {
    let line =
        r#"{"eps":0.2,"op":1e300,"oq":18.0,"pq":15.2,"oi":17.3,"pi":12.0,"range_lower":19.5}"#;
    let out = run(afala().arg("check"), Some(line.as_bytes()));
    let text = String::from_utf8(out.stdout).unwrap();
    let v: serde_json::Value = serde_json::from_str(text.trim()).unwrap();
    let message = v["error"].as_str().unwrap();
    assert!(message.starts_with("op = 1e300 is too large"), "{message}");
    assert!(message.len() < 120, "{message}");
}

#[test]
fn localize_rejects_a_distance_beyond_the_limit_naming_the_edge() {
    let input = example().replacen("20.15", "1e300", 1);
    let out = run(
        afala().args(["localize", "--input", "-"]),
        Some(input.as_bytes()),
    );
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("edge 0 (0, 1) has distance 1e300: it must be at most 1e150"),
        "{err}"
    );
}

#[test]
fn an_error_model_replaces_eps() {
    let input = example().replacen(
        r#""eps": 0.2,"#,
        r#""error_model": {"law": {"constant": {"eps": 0.2}}},"#,
        1,
    );
    assert!(!input.contains(r#""eps": 0.2,"#));
    let out = run(
        afala().args(["localize", "--input", "-"]),
        Some(input.as_bytes()),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["metrics"]["localized"].as_u64().unwrap() >= 3);
}

#[test]
fn plot_draws_the_simulators_network_picture() {
    let dir = tmp("first-use-plot");
    let svg = dir.join("net.svg");
    let out = run(
        afala()
            .args(["localize", "--input", "-", "--plot"])
            .arg(&svg),
        Some(example().as_bytes()),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stdout.is_empty(), "--plot alone writes no JSON");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg"), "{}", &text[..80.min(text.len())]);
    for needle in ["nodes localized", "initial triangle", "not localized ("] {
        assert!(text.contains(needle), "{needle}");
    }
    let png = dir.join("net.png");
    let out = run(
        afala()
            .args(["localize", "--input", "-", "--plot"])
            .arg(&png),
        Some(example().as_bytes()),
    );
    assert!(!out.status.success(), "--plot writes SVG only");
}

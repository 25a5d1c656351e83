//! End-to-end tests of `afala track`, running the built binary: one line
//! per epoch with `localize`'s schema and `"epoch"`, one frame across
//! epochs, and bad input named by its line with every complete epoch's
//! output kept.

mod common;
use common::{afala, run};

/// Twelve nodes on a jittered grid, node v moved by `shift · (v mod 3)`.
fn positions(shift: f64) -> Vec<[f64; 2]> {
    (0..12)
        .map(|v| {
            let (x, y) = ((v % 4) as f64 * 9.0, (v / 4) as f64 * 9.0);
            let jitter = ((v * 7) % 5) as f64 * 0.8;
            [x + jitter + shift * (v % 3) as f64, y + 0.5 * jitter]
        })
        .collect()
}

/// One epoch's line: every pair within 16 measured (but `skip`), with
/// `extra` fields.
fn epoch(k: u64, shift: f64, skip: &[(usize, usize)], extra: &str) -> String {
    let pts = positions(shift);
    let mut edges = Vec::new();
    for a in 0..pts.len() {
        for b in a + 1..pts.len() {
            let d = (pts[a][0] - pts[b][0]).hypot(pts[a][1] - pts[b][1]);
            if d <= 16.0 && !skip.contains(&(a, b)) {
                edges.push(format!(r#"{{"a":{a},"b":{b},"distance":{d}}}"#));
            }
        }
    }
    format!(r#"{{"epoch":{k},{extra}"edges":[{}]}}"#, edges.join(","))
}

fn stream() -> String {
    [
        epoch(0, 0.0, &[], r#""nodes":12,"eps":0.05,"#),
        epoch(1, 0.1, &[(0, 1), (4, 5)], r#""motion":0.25,"#),
        epoch(
            3,
            0.2,
            &[(0, 4)],
            r#""motions":[0.25,0.25,0.25,0.25,0.25,0.25,0.25,0.25,0.25,0.25,0.25,0.25],"#,
        ),
    ]
    .join("\n")
        + "\n"
}

fn track(input: &str) -> std::process::Output {
    run(afala().args(["track"]), Some(input.as_bytes()))
}

fn lines(out: &std::process::Output) -> Vec<serde_json::Value> {
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).expect("each output line is JSON"))
        .collect()
}

#[test]
fn one_line_per_epoch_in_one_frame() {
    let out = track(&stream());
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let lines = lines(&out);
    assert_eq!(lines.len(), 3);
    let epochs: Vec<u64> = lines.iter().map(|l| l["epoch"].as_u64().unwrap()).collect();
    assert_eq!(epochs, [0, 1, 3]);
    assert!(String::from_utf8_lossy(&out.stdout).starts_with(r#"{"epoch":0,"params":{"#));
    for line in &lines {
        assert_eq!(line["nodes"].as_array().unwrap().len(), 12);
        assert_eq!(line["metrics"]["localized"].as_u64(), Some(12));
    }
    // Sides carry from the second epoch on ("carried": true, theorem 5);
    // the first has nothing to carry, and "carried" is absent when false.
    let carried = |l: &serde_json::Value| {
        let nodes = l["nodes"].as_array().unwrap();
        for n in nodes {
            let flag = n.get("carried");
            assert!(flag.is_none() || flag == Some(&serde_json::Value::Bool(true)));
            assert_eq!(flag.is_some(), n["provenance"]["theorem"] == 5);
        }
        nodes.iter().filter(|n| n.get("carried").is_some()).count()
    };
    assert_eq!(carried(&lines[0]), 0);
    assert!(carried(&lines[1]) > 0 && carried(&lines[2]) > 0);
    // The lost links are carried: the epoch's network still has them.
    let edges = |l: &serde_json::Value| l["params"]["edges"].as_u64().unwrap();
    assert_eq!(edges(&lines[1]), edges(&lines[0]));
    // One frame: every estimate moves about as far as its node did.
    let est = |l: &serde_json::Value, v: usize| {
        let e = &l["nodes"][v]["estimate"];
        [e[0].as_f64().unwrap(), e[1].as_f64().unwrap()]
    };
    for v in 0..12 {
        let (a, b) = (est(&lines[0], v), est(&lines[2], v));
        assert!(
            (a[0] - b[0]).hypot(a[1] - b[1]) < 1.0,
            "node {v}: {a:?} then {b:?}"
        );
    }
}

/// Runs `bad` after the first two epochs of [`stream`]; the two lines are
/// written, then the error names line 3.
fn fails_on_third_line(bad: &str, message: &str) {
    let s = stream();
    let good: Vec<&str> = s.lines().take(2).collect();
    let input = format!("{}\n{}\n{bad}", good[0], good[1]);
    let out = track(&input);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(lines(&out).len(), 2, "the complete epochs are kept");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("line 3: ") && err.contains(message), "{err}");
}

#[test]
fn bad_input_is_named_and_complete_epochs_are_kept() {
    fails_on_third_line(
        r#"{"epoch":2,"motion":0.1,"edges":[{"a":0,"b":12,"distance":5.0}]}"#,
        "12",
    );
    fails_on_third_line(r#"{"epoch":2,"motion":-0.1,"edges":[]}"#, "motion bound");
    fails_on_third_line(
        r#"{"epoch":1,"motion":0.1,"edges":[]}"#,
        "epochs must increase",
    );
    fails_on_third_line(r#"{"epoch":2,"edges":[]}"#, "no \"motion\"");
    fails_on_third_line(
        r#"{"epoch":2,"motion":0.1,"edges":[{"a":0,"b":1,"#,
        "cut line",
    );
    fails_on_third_line(
        r#"{"epoch":2,"motion":0.1,"nodes":12,"edges":[]}"#,
        "first line only",
    );
    fails_on_third_line(
        r#"{"epoch":2,"motions":[0.1,0.1],"edges":[]}"#,
        "2 per-node motion bounds given for 12 nodes",
    );
    // Node 1 cannot be 40 away from node 0 after moving 0.1.
    fails_on_third_line(
        r#"{"epoch":2,"motion":0.1,"edges":[{"a":0,"b":1,"distance":40.0}]}"#,
        "pair (0, 1): the reading of epoch 2",
    );
    let out = track(r#"{"epoch":0,"edges":[]}"#);
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("line 1: the first line needs \"nodes\"")
    );
}

#[test]
fn simulate_epochs_compares_track_with_a_fresh_localize() {
    let out = run(
        afala().args([
            "simulate",
            "--nodes",
            "40",
            "--radius",
            "40",
            "--delta",
            "0.2",
            "--epochs",
            "2",
            "--speed",
            "0.5",
            "--link-loss",
            "0.1",
            "--seed",
            "5",
        ]),
        None,
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let lines = lines(&out);
    assert_eq!(lines.len(), 3);
    for (k, line) in lines.iter().enumerate() {
        assert_eq!(line["epoch"].as_u64(), Some(k as u64));
        assert!(line["track"]["localized"].as_u64().unwrap() >= 3);
        assert!(line["snapshot"]["seconds"].as_f64().unwrap() >= 0.0);
        assert_eq!(line["snapshot"]["carried"].as_u64(), Some(0));
        assert_eq!(line["track"]["carried"].as_u64().unwrap() > 0, k > 0);
    }
    let bad = run(
        afala().args([
            "simulate",
            "--nodes",
            "40",
            "--radius",
            "40",
            "--delta",
            "0.2",
            "--epochs",
            "2",
            "--link-loss",
            "1.5",
        ]),
        None,
    );
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("link_loss"));
}

#[test]
fn the_first_line_states_how_absent_pairs_are_read() {
    let input = [
        epoch(0, 0.0, &[], r#""nodes":12,"eps":0.05,"absent":"unknown","#),
        epoch(1, 0.1, &[(0, 1)], r#""motion":0.25,"#),
    ]
    .join("\n")
        + "\n";
    let out = track(&input);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for line in lines(&out) {
        assert_eq!(line["params"]["absent"], "unknown", "{line}");
    }
    // Only the first line sets it up.
    let late = [
        epoch(0, 0.0, &[], r#""nodes":12,"eps":0.05,"#),
        epoch(1, 0.1, &[], r#""motion":0.25,"absent":"unknown","#),
    ]
    .join("\n")
        + "\n";
    let out = track(&late);
    assert!(!out.status.success());
    assert_eq!(lines(&out).len(), 1);
    assert!(String::from_utf8_lossy(&out.stderr).contains("\"absent\" belong on the first line"));
}

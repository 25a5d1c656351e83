//! Bad input to the moving-swarm commands gets a clear error naming what is
//! wrong, never a silent wrong answer: every parameter of `afala simulate
//! --epochs` (and the snapshot-only flags it would ignore), and the epoch
//! lines of `afala track` (motions of the wrong sign or length, epochs out
//! of order, a reading that empties a fused interval, a cut line), with
//! every complete epoch's output kept.

mod common;
use common::{afala, run};

fn stderr(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn every_simulate_epochs_parameter_is_checked() {
    let base = [
        "simulate", "--nodes", "30", "--radius", "40", "--delta", "0.2", "--epochs", "2",
    ];
    let cases: &[(&[&str], &str)] = &[
        (&["--side", "nan"], "side"),
        (&["--side", "0"], "side"),
        (&["--speed=-1"], "speed"),
        (&["--speed", "nan"], "speed"),
        (&["--speed", "inf"], "speed"),
        (&["--speed", "1e200"], "speed"),
        (&["--radius", "nan"], "radius"),
        (&["--radius", "0"], "radius"),
        (&["--delta", "nan"], "delta"),
        (&["--epsilon=-1"], "epsilon"),
        (&["--nodes", "2"], "nodes"),
        (&["--epochs", "0"], "epochs"),
        (&["--link-loss", "nan"], "link_loss"),
        (&["--link-loss", "1"], "link_loss"),
        (&["--dmax", "0.1"], "not --dmax"),
        (&["--method", "sela"], "not --method"),
        (&["--outliers", "0.1"], "not --outliers"),
        (&["--nlos-fraction", "0.1"], "not --nlos-fraction"),
        (&["--radius-min", "10"], "not --radius-min"),
        (&["--error-model", "affine:0.1,0.01"], "not --error-model"),
        (&["--altitude-spread", "5"], "not --altitude-spread"),
    ];
    for (extra, named) in cases {
        let out = run(afala().args(base).args(*extra), None);
        assert_eq!(out.status.code(), Some(2), "{extra:?}: {}", stderr(&out));
        assert!(out.stdout.is_empty(), "{extra:?}: output written");
        let err = stderr(&out);
        assert!(err.contains(named), "{extra:?}: {err}");
        assert!(!err.contains("initial triangle"), "{extra:?}: {err}");
    }
}

/// Four nodes on a square of side 10, all six pairs measured exactly.
fn square(k: u64, extra: &str) -> String {
    let pts = [[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0f64]];
    let mut edges = Vec::new();
    for a in 0..4 {
        for b in a + 1..4 {
            let d = (pts[a][0] - pts[b][0]).hypot(pts[a][1] - pts[b][1]);
            edges.push(format!(r#"{{"a":{a},"b":{b},"distance":{d}}}"#));
        }
    }
    format!(r#"{{"epoch":{k},{extra}"edges":[{}]}}"#, edges.join(","))
}

/// `bad` as the third line after two good epochs: exit 2, both epochs'
/// lines written, the error names line 3 and says `message`.
fn third_line_fails(bad: &str, message: &str) {
    let input = format!(
        "{}\n{}\n{bad}",
        square(0, r#""nodes":4,"eps":0.1,"#),
        square(1, r#""motion":0.1,"#)
    );
    let out = run(afala().args(["track"]), Some(input.as_bytes()));
    assert_eq!(out.status.code(), Some(2), "{bad}: {}", stderr(&out));
    let written = String::from_utf8_lossy(&out.stdout);
    let epochs: Vec<u64> = written
        .lines()
        .map(|l| {
            serde_json::from_str::<serde_json::Value>(l).unwrap()["epoch"]
                .as_u64()
                .unwrap()
        })
        .collect();
    assert_eq!(epochs, [0, 1], "{bad}: the complete epochs are kept");
    let err = stderr(&out);
    assert!(
        err.contains("line 3: ") && err.contains(message),
        "{bad}: {err}"
    );
}

#[test]
fn track_names_every_bad_epoch_line() {
    // An unknown node.
    third_line_fails(
        r#"{"epoch":2,"motion":0.1,"edges":[{"a":0,"b":4,"distance":5.0}]}"#,
        "4",
    );
    // Motion bounds: negative, per node (the node named), the wrong count,
    // not a number.
    third_line_fails(r#"{"epoch":2,"motion":-0.5,"edges":[]}"#, "motion bound");
    third_line_fails(
        r#"{"epoch":2,"motions":[0.1,0.1,-0.1,0.1],"edges":[]}"#,
        "motion bound of node 2",
    );
    third_line_fails(
        r#"{"epoch":2,"motions":[0.1,0.1,0.1,0.1,0.1],"edges":[]}"#,
        "5 per-node motion bounds given for 4 nodes",
    );
    third_line_fails(
        r#"{"epoch":2,"motions":[0.1,null,0.1,0.1],"edges":[]}"#,
        "not an epoch line",
    );
    third_line_fails(
        r#"{"epoch":2,"motion":"fast","edges":[]}"#,
        "not an epoch line",
    );
    // Epochs out of order, or repeated.
    third_line_fails(
        r#"{"epoch":0,"motion":0.1,"edges":[]}"#,
        "epoch 0 after epoch 1",
    );
    third_line_fails(
        r#"{"epoch":1,"motion":0.1,"edges":[]}"#,
        "epoch 1 after epoch 1",
    );
    // A reading that empties the fused interval: the pair and both epochs.
    third_line_fails(
        r#"{"epoch":2,"motion":0.1,"edges":[{"a":2,"b":0,"distance":20.0}]}"#,
        "pair (0, 2): the reading of epoch 2",
    );
    third_line_fails(
        r#"{"epoch":2,"motion":0.1,"edges":[{"a":2,"b":0,"distance":20.0}]}"#,
        "carried from epoch 1",
    );
    // A bad reading.
    third_line_fails(
        r#"{"epoch":2,"motion":0.1,"edges":[{"a":1,"b":0,"distance":-3.0}]}"#,
        "epoch 2",
    );
    // A line cut mid-way.
    third_line_fails(r#"{"epoch":2,"motion":0.1,"edges":[{"a":0,"#, "cut line");
}

#[test]
fn a_stream_cut_after_a_complete_line_is_complete() {
    let input = format!(
        "{}\n{}",
        square(0, r#""nodes":4,"eps":0.1,"#),
        square(1, r#""motion":0.1,"#)
    );
    let out = run(afala().args(["track"]), Some(input.as_bytes()));
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(String::from_utf8_lossy(&out.stdout).lines().count(), 2);
}

//! `afala check` end to end: the docs/design.md §6 contract.

mod common;
use common::{afala, run};

fn check(args: &[&str], input: &str) -> (Vec<serde_json::Value>, i32) {
    let out = run(afala().arg("check").args(args), Some(input.as_bytes()));
    let lines = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).expect("every output line is JSON"))
        .collect();
    (lines, out.status.code().unwrap())
}

const T2: &str = r#"{"eps":0.2,"op":20.1,"oq":18.0,"pq":15.2,"oi":17.3,"pi":12.0,"qi":3.2}"#;
const T1: &str =
    r#"{"eps":0.2,"op":20.1,"oq":18.0,"pq":15.2,"oi":17.3,"pi":12.0,"range_lower":19.5}"#;

#[test]
fn answers_in_order_with_bounds() {
    let (out, code) = check(&[], &format!("{T2}\n{T1}\n"));
    assert_eq!(code, 0);
    assert_eq!(out.len(), 2);
    assert_eq!(out[0]["verdict"], "same");
    assert_eq!(out[1]["verdict"], "opposite");
    for o in &out {
        for side in ["same", "opposite"] {
            let (min, max) = (
                o[side]["min"].as_f64().unwrap(),
                o[side]["max"].as_f64().unwrap(),
            );
            assert!(0.0 <= min && min <= max);
        }
    }
}

#[test]
fn bad_lines_are_reported_and_the_rest_answered() {
    let input = format!("{T2}\nnot json\n{{\"eps\":0.2}}\n{T1}\n");
    let (out, code) = check(&[], &input);
    assert_eq!(code, 1, "a failed line makes the exit status 1");
    assert_eq!(out.len(), 4);
    assert_eq!(out[0]["verdict"], "same");
    assert!(out[1]["error"].is_string());
    assert!(out[2]["error"].is_string());
    assert_eq!(out[3]["verdict"], "opposite");
}

#[test]
fn grid_method_answers_the_same_contract() {
    let (out, code) = check(&["--method", "grid"], &format!("{T1}\n"));
    assert_eq!(code, 0);
    assert_eq!(out[0]["verdict"], "opposite");
    assert!(out[0]["same"]["max"].as_f64().unwrap() < 19.5);
}

#[test]
fn many_lines_keep_their_order_across_batches() {
    // Alternate the two inputs over several parallel batches.
    let input: String = (0..300)
        .map(|k| format!("{}\n", if k % 2 == 0 { T2 } else { T1 }))
        .collect();
    let (out, code) = check(&["--batch", "7"], &input);
    assert_eq!(code, 0);
    assert_eq!(out.len(), 300);
    for (k, o) in out.iter().enumerate() {
        assert_eq!(o["verdict"], if k % 2 == 0 { "same" } else { "opposite" });
    }
}

#[test]
fn chunks_with_shared_references_answer_as_single_lines() {
    // Five configurations over two references, 500 lines: several
    // parallel chunks in one batch, each with its own region cache.
    let distinct = [
        T2,
        T1,
        r#"{"eps":0.2,"op":20.1,"oq":18.0,"pq":15.2,"oi":25.0,"pi":9.0,"qi":12.0}"#,
        r#"{"eps":0.5,"op":30.0,"oq":22.0,"pq":19.0,"oi":21.0,"pi":28.0,"qi":30.0}"#,
        r#"{"eps":0.5,"op":30.0,"oq":22.0,"pq":19.0,"oi":35.0,"pi":12.0,"range_lower":25.0}"#,
    ];
    let alone: Vec<serde_json::Value> = distinct
        .iter()
        .map(|l| check(&[], &format!("{l}\n")).0.remove(0))
        .collect();
    let input: String = (0..500)
        .map(|k| format!("{}\n", distinct[(k / 3) % distinct.len()]))
        .collect();
    let (out, code) = check(&[], &input);
    assert_eq!(code, 0);
    assert_eq!(out.len(), 500);
    for (k, o) in out.iter().enumerate() {
        assert_eq!(o, &alone[(k / 3) % distinct.len()], "line {k}");
    }
}

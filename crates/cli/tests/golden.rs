//! Golden outputs: `afala check`, `simulate`, `localize` and `sweep` on fixed
//! inputs, compared byte for byte with files under `tests/golden/`.
//!
//! These pin the behaviour while the code is restructured: a change of any
//! output must come in a commit that says why. To accept a deliberate change,
//! re-bless the files and commit them with the reason:
//!
//! ```text
//! AFALA_BLESS=1 cargo test -p afala-cli --test golden
//! ```

use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus};

mod common;
use common::{afala, tmp, without_timing};

/// Runs `cmd` and returns its standard output and status.
fn run_ok(cmd: &mut Command, stdin: Option<&[u8]>) -> (Vec<u8>, ExitStatus) {
    let out = common::run(cmd, stdin);
    (out.stdout, out.status)
}

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

fn repo_file(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(rel)
}

/// Compares `actual` with the golden file `name`, or rewrites it under
/// `AFALA_BLESS=1`.
fn assert_golden(name: &str, actual: &[u8]) {
    let path = golden_dir().join(name);
    if std::env::var_os("AFALA_BLESS").is_some() {
        std::fs::create_dir_all(golden_dir()).unwrap();
        std::fs::write(&path, actual).unwrap();
        return;
    }
    let expected = std::fs::read(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (bless with AFALA_BLESS=1)", path.display()));
    if expected != actual {
        let (e, a) = (
            String::from_utf8_lossy(&expected),
            String::from_utf8_lossy(actual),
        );
        let line = e
            .lines()
            .zip(a.lines())
            .position(|(x, y)| x != y)
            .unwrap_or(e.lines().count().min(a.lines().count()));
        panic!(
            "{name} differs from its golden file at line {}:\n  golden: {}\n  now:    {}\n\
             (if the change is deliberate: AFALA_BLESS=1 cargo test -p afala-cli --test golden, \
             and say why in the commit)",
            line + 1,
            e.lines().nth(line).unwrap_or("<end>"),
            a.lines().nth(line).unwrap_or("<end>"),
        );
    }
}

#[test]
fn check_lines() {
    let input = concat!(
        r#"{"eps":0.2,"op":20.1,"oq":18.0,"pq":15.2,"oi":17.3,"pi":12.0,"qi":3.2}"#,
        "\n",
        r#"{"eps":0.2,"op":20.1,"oq":18.0,"pq":15.2,"oi":17.3,"pi":12.0,"range_lower":19.5}"#,
        "\n",
        r#"{"eps":1.0,"op":20.0,"oq":15.0,"pq":15.0,"oi":14.0,"pi":14.0,"qi":10.0}"#,
        "\n",
        r#"{"eps":3.0,"op":25.0,"oq":20.0,"pq":18.0,"oi":19.0,"pi":16.0,"qi":30.0}"#,
        "\n",
        r#"{"eps":0.02,"op":10.0,"oq":1.0,"pq":1.0,"oi":30.0,"pi":30.0,"qi":1.0}"#,
        "\n",
        r#"{"eps":0.2,"op":20.1,"oq":18.0,"pq":15.2,"oi":17.3,"pi":12.0}"#,
        "\n",
        r#"{"eps":-1,"op":20.1,"oq":18.0,"pq":15.2,"oi":17.3,"pi":12.0,"qi":3.2}"#,
        "\n",
    );
    let (out, status) = run_ok(afala().arg("check"), Some(input.as_bytes()));
    assert_eq!(status.code(), Some(1), "bad lines make the exit status 1");
    assert_golden("check.jsonl", &out);
    let (grid, _) = run_ok(
        afala().args(["check", "--method", "grid"]),
        Some(input.as_bytes()),
    );
    assert_golden("check_grid.jsonl", &grid);
}

#[test]
fn simulate_every_method() {
    for method in ["afala", "afala-grid", "tla", "sela", "robust-quad"] {
        let (out, status) = run_ok(
            afala().args([
                "simulate", "--nodes", "80", "--radius", "25", "--delta", "0.5", "--seed", "7",
                "--method", method,
            ]),
            None,
        );
        assert!(status.success());
        assert_golden(&format!("simulate_{method}.json"), &out);
    }
    let (out, status) = run_ok(
        afala().args([
            "simulate",
            "--nodes",
            "100",
            "--radius",
            "20",
            "--delta",
            "1",
            "--dmax",
            "0.5",
            "--triangle",
            "random",
            "--seed",
            "5",
        ]),
        None,
    );
    assert!(status.success());
    assert_golden("simulate_random_motion.json", &out);
}

#[test]
fn localize_example_network() {
    let input = repo_file("examples/network.json");
    for (name, extra) in [
        ("localize.json", &[][..]),
        (
            "localize_random.json",
            &["--triangle", "random", "--seed", "3"][..],
        ),
        (
            "localize_given.json",
            &["--given", "0,1,2", "--no-refine"][..],
        ),
    ] {
        let (out, status) = run_ok(
            afala()
                .args(["localize", "--input"])
                .arg(&input)
                .args(["--json", "-"])
                .args(extra),
            None,
        );
        assert!(status.success(), "{name}");
        // The input path is echoed in params; keep the golden machine-free.
        let text = String::from_utf8(out).unwrap();
        let text = text.replace(input.to_str().unwrap(), "examples/network.json");
        assert_golden(name, text.as_bytes());
    }
}

#[test]
fn sweep_csv() {
    let dir = tmp("sweep");
    let (_, status) = run_ok(
        afala()
            .args([
                "sweep",
                "--figure",
                "7",
                "--instances",
                "3",
                "--seed",
                "2",
                "--out",
            ])
            .arg(&dir)
            .args(["--threads", "2"]),
        None,
    );
    assert!(status.success());
    let csv = std::fs::read_to_string(dir.join("fig7.csv")).unwrap();
    assert_golden("sweep_fig7.csv", without_timing(&csv).as_bytes());
    let _ = std::fs::remove_dir_all(&dir);
}

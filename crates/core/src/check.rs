//! The `afala check` line protocol (docs/design.md §6): one JSON object per
//! line in (a [`LocalConfig`] in its serde form, [`ConfigLine`]), one per
//! line out (a [`Decision`], or `{"error":"…"}`).
//!
//! ```
//! use afala_core::check::answer_line;
//! use afala_core::criterion::Exact;
//! let out = answer_line(r#"{"eps":0.2,"op":20.1,"oq":18.0,"pq":15.2,"oi":17.3,"pi":12.0,"qi":23.4}"#, &Exact::default());
//! assert!(out.ok);
//! assert!(out.json.starts_with(r#"{"verdict":"opposite","#));
//! let bad = answer_line(r#"{"eps":-1,"op":20.1,"oq":18.0,"pq":15.2,"oi":17.3,"pi":12.0,"qi":3.0}"#, &Exact::default());
//! assert!(!bad.ok && bad.json.starts_with(r#"{"error":"#));
//! // Any distance may be [lo, hi]; eps may go when all are.
//! let iv = answer_line(r#"{"op":[19.9,20.3],"oq":[17.8,18.2],"pq":[15.0,15.4],"oi":[17.1,17.5],"pi":[11.8,12.2],"qi":[23.2,23.6]}"#, &Exact::default());
//! assert!(iv.ok && iv.json.starts_with(r#"{"verdict":"opposite","#));
//! ```

use crate::criterion::Criterion;
use crate::{ConfigLine, Decision, LocalConfig};

/// The answer to one line: its JSON text and whether it succeeded.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Answer {
    /// The output line (without newline).
    pub json: String,
    /// False when the line was an error.
    pub ok: bool,
}

/// Answers one input line with `criterion`; never panics. A line that cannot
/// be parsed or decided gives `{"error":"…"}`.
pub fn answer_line(line: &str, criterion: &dyn Criterion) -> Answer {
    answer(line, |cfg| criterion.decide(cfg))
}

/// [`answer_line`] through the criterion's cache (for [`Exact`], a
/// [`RegionCache`](crate::criterion::RegionCache)): lines that share a
/// reference (o, p, q) with a recent one reuse its R_q. The answer is the
/// same.
///
/// [`Exact`]: crate::criterion::Exact
///
/// ```
/// use afala_core::check::{answer_line, answer_line_cached};
/// use afala_core::criterion::{Exact, RegionCache};
/// let (exact, mut cache) = (Exact::default(), RegionCache::default());
/// // Two nodes i against one reference.
/// for line in [
///     r#"{"eps":0.2,"op":20.1,"oq":18.0,"pq":15.2,"oi":17.3,"pi":12.0,"qi":23.4}"#,
///     r#"{"eps":0.2,"op":20.1,"oq":18.0,"pq":15.2,"oi":25.0,"pi":9.0,"range_lower":30.0}"#,
/// ] {
///     assert_eq!(answer_line_cached(line, &exact, &mut cache), answer_line(line, &exact));
/// }
/// assert_eq!(cache.hits(), 1);
/// ```
pub fn answer_line_cached<C: Criterion>(line: &str, criterion: &C, cache: &mut C::Cache) -> Answer {
    answer(line, |cfg| criterion.decide_cached(cfg, cache))
}

fn answer(
    line: &str,
    decide: impl FnOnce(&LocalConfig) -> Result<Decision, crate::ConfigError>,
) -> Answer {
    // Parsed in two steps (the wire form, then validation) so that a
    // validation error reads as itself, not as a JSON syntax error.
    let result = serde_json::from_str::<ConfigLine>(line)
        .map_err(|e| format!("invalid input line: {e}"))
        .and_then(|l| LocalConfig::try_from(l).map_err(|e| e.to_string()))
        .and_then(|cfg| decide(&cfg).map_err(|e| e.to_string()));
    match result {
        Ok(decision) => match serde_json::to_string(&decision) {
            Ok(json) => Answer { json, ok: true },
            Err(e) => error_answer(&format!("could not encode the answer: {e}")),
        },
        Err(message) => error_answer(&message),
    }
}

fn error_answer(message: &str) -> Answer {
    let json = serde_json::json!({ "error": message }).to_string();
    Answer { json, ok: false }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Verdict;
    use crate::criterion::Exact;

    const BASE: &str = r#""eps":0.2,"op":20.1,"oq":18.0,"pq":15.2,"oi":17.3,"pi":12.0"#;

    fn ask(extra: &str) -> Answer {
        answer_line(&format!("{{{BASE}{extra}}}"), &Exact::default())
    }

    #[test]
    fn theorem_1_and_2_lines() {
        let a = ask(r#","range_lower":19.5"#);
        assert!(a.ok, "{}", a.json);
        let r: Decision = serde_json::from_str(&a.json).unwrap();
        assert_eq!(r.verdict, Verdict::Opposite);
        let a = ask(r#","qi":3.2"#);
        let r: Decision = serde_json::from_str(&a.json).unwrap();
        assert_eq!(r.verdict, Verdict::Same);
    }

    #[test]
    fn missing_eps_is_named() {
        let a = answer_line(
            r#"{"op":[19.9,20.3],"oq":18.0,"pq":[15.0,15.4],"oi":[17.1,17.5],"pi":[11.8,12.2],"range_lower":9}"#,
            &Exact::default(),
        );
        assert!(
            !a.ok && a.json.contains("oq is a reading but no eps"),
            "{}",
            a.json
        );
        let a = answer_line(
            r#"{"op":[0.0,20.3],"oq":[17.8,18.2],"pq":[15.0,15.4],"oi":[17.1,17.5],"pi":[11.8,12.2],"range_lower":9}"#,
            &Exact::default(),
        );
        assert!(
            !a.ok && a.json.contains("op's lower end must be positive"),
            "{}",
            a.json
        );
    }

    #[test]
    fn errors_are_lines_not_panics() {
        for (extra, needle) in [
            ("", "missing the third constraint"),
            (r#","qi":3.0,"range_lower":19.5"#, "not both"),
            (r#","qi":3.0,"rnage_lower":1"#, "unknown field"),
            (r#","qi":-3.0"#, "must not be negative"),
            (
                r#","qi":[3.5,3.0]"#,
                "qi = [3.5, 3]: the lower end exceeds the upper end",
            ),
            (r#","qi":[-1.0,3.0]"#, "qi must not be negative"),
            (r#","qi":[1.0,2.0,3.0]"#, "two-element array"),
        ] {
            let a = ask(extra);
            assert!(!a.ok);
            assert!(a.json.contains(needle), "{} lacks {needle}", a.json);
        }
        for line in [
            "",
            "not json",
            "[1,2]",
            r#"{"eps":"x"}"#,
            r#"{"eps":1e999,"op":1,"oq":1,"pq":1,"oi":1,"pi":1,"qi":1}"#,
        ] {
            let a = answer_line(line, &Exact::default());
            assert!(
                !a.ok && a.json.starts_with(r#"{"error":"#),
                "{line}: {}",
                a.json
            );
        }
    }
}

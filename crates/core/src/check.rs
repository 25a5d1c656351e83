//! The `afala check` line protocol (DESIGN.md §6): one JSON object per
//! line in, one per line out.
//!
//! ```
//! use afala_core::check::answer_line;
//! use afala_core::criterion::Exact;
//! let out = answer_line(r#"{"eps":0.2,"op":20.1,"oq":18.0,"pq":15.2,"oi":17.3,"pi":12.0,"qi":23.4}"#, &Exact::default());
//! assert!(out.ok);
//! assert!(out.json.starts_with(r#"{"verdict":"opposite","#));
//! let bad = answer_line(r#"{"eps":-1,"op":20.1,"oq":18.0,"pq":15.2,"oi":17.3,"pi":12.0,"qi":3.0}"#, &Exact::default());
//! assert!(!bad.ok && bad.json.starts_with(r#"{"error":"#));
//! ```

use afala_geom::DistanceBounds;
use serde::{Deserialize, Serialize};

use crate::criterion::{Criterion, RegionCache};
use crate::{Decision, LocalConfig, ThirdConstraint, Verdict};

/// One input line. Exactly one of `qi` (Theorem 2) and `range_lower`
/// (D_qi, Theorem 1) must be present; unknown fields are rejected so that a
/// misspelt key is an error rather than silently ignored.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Request {
    /// Error bound ε.
    pub eps: f64,
    /// d̂_op.
    pub op: f64,
    /// d̂_oq.
    pub oq: f64,
    /// d̂_pq.
    pub pq: f64,
    /// d̂_oi.
    pub oi: f64,
    /// d̂_pi.
    pub pi: f64,
    /// d̂_qi, when q and i are neighbours.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub qi: Option<f64>,
    /// D_qi, when they are not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub range_lower: Option<f64>,
}

impl Request {
    /// The validated configuration.
    ///
    /// # Errors
    /// A message naming the problem (missing or doubled third constraint,
    /// or any [`ConfigError`](crate::ConfigError)).
    pub fn config(&self) -> Result<LocalConfig, String> {
        let third = match (self.qi, self.range_lower) {
            (Some(qi), None) => ThirdConstraint::Measured(qi),
            (None, Some(d)) => ThirdConstraint::RangeLower(d),
            (Some(_), Some(_)) => {
                return Err("give exactly one of \"qi\" (q and i are neighbours) and \"range_lower\" (they are not), not both".into());
            }
            (None, None) => {
                return Err("missing the third constraint: give \"qi\" (q and i are neighbours) or \"range_lower\" (they are not)".into());
            }
        };
        LocalConfig::new(self.eps, self.op, self.oq, self.pq, self.oi, self.pi, third)
            .map_err(|e| e.to_string())
    }
}

/// One output line for a decided input.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Response {
    /// Where i lies relative to q across line o–p.
    pub verdict: Verdict,
    /// Bounds between R_q and R_i on q's side, `null` when that region is empty.
    pub same: Option<DistanceBounds>,
    /// Bounds between R_q and R_i on the other side, `null` when empty.
    pub opposite: Option<DistanceBounds>,
}

impl From<Decision> for Response {
    fn from(d: Decision) -> Self {
        Self {
            verdict: d.verdict,
            same: d.same,
            opposite: d.opposite,
        }
    }
}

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

/// [`answer_line`] through a [`RegionCache`]: lines that share a reference
/// (o, p, q) with a recent one reuse its R_q. The answer is the same.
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
pub fn answer_line_cached(
    line: &str,
    criterion: &dyn Criterion,
    cache: &mut RegionCache,
) -> Answer {
    answer(line, |cfg| criterion.decide_cached(cfg, cache))
}

fn answer(
    line: &str,
    decide: impl FnOnce(&LocalConfig) -> Result<Decision, crate::ConfigError>,
) -> Answer {
    let result = serde_json::from_str::<Request>(line)
        .map_err(|e| format!("invalid input line: {e}"))
        .and_then(|r| r.config())
        .and_then(|cfg| decide(&cfg).map_err(|e| e.to_string()));
    match result {
        Ok(decision) => match serde_json::to_string(&Response::from(decision)) {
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
    use crate::criterion::Exact;

    const BASE: &str = r#""eps":0.2,"op":20.1,"oq":18.0,"pq":15.2,"oi":17.3,"pi":12.0"#;

    fn ask(extra: &str) -> Answer {
        answer_line(&format!("{{{BASE}{extra}}}"), &Exact::default())
    }

    #[test]
    fn theorem_1_and_2_lines() {
        let a = ask(r#","range_lower":19.5"#);
        assert!(a.ok, "{}", a.json);
        let r: Response = serde_json::from_str(&a.json).unwrap();
        assert_eq!(r.verdict, Verdict::Opposite);
        let a = ask(r#","qi":3.2"#);
        let r: Response = serde_json::from_str(&a.json).unwrap();
        assert_eq!(r.verdict, Verdict::Same);
    }

    #[test]
    fn errors_are_lines_not_panics() {
        for (extra, needle) in [
            ("", "missing the third constraint"),
            (r#","qi":3.0,"range_lower":19.5"#, "not both"),
            (r#","qi":3.0,"rnage_lower":1"#, "unknown field"),
            (r#","qi":-3.0"#, "must not be negative"),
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

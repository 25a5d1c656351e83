//! (d) Invariance of the pipeline *true positions + errors → measured
//! configuration → verdict*.
//!
//! - Rotating, translating or reflecting the truth (same errors) leaves the
//!   measured distances equal up to f64 rounding, so the verdict must not
//!   change, except for configurations within a rounding/polygonization band
//!   of a decision boundary, and the bounds move by at most that band.
//! - Relabelling: swapping the roles of q and i is an exact symmetry of the
//!   criterion (both regions are built the same way, the relation "same
//!   side" is symmetric, and D_qi = min(max D_q¹, max D_i¹) − ε is symmetric
//!   too), so the verdict is the same. Swapping o and p is *not* an
//!   invariance: the frame is fixed at o and p is the uncertain end, so the
//!   relaxed regions differ and one labelling may decide where the other is
//!   ambiguous. What holds there is non-contradiction: from a truth, both
//!   labellings are sound, so they never decide opposite sides.
//! - Every pair may be given as an interval around its true distance
//!   instead of a reading; the same invariances hold.
//! - Scaling every distance and ε by k scales the bounds by k, within the
//!   tolerance-relative looseness (τ = ε/400 per region, so 4τ·k), and the
//!   verdict is unchanged outside that band.

use afala_core::criterion::{Criterion, Exact};
use afala_core::point::dist;
use afala_core::{Decision, LocalConfig, Measurement, ThirdConstraint, Verdict};
use afala_geom::DistanceBounds;
use afala_verify::cases::cases;
use afala_verify::flip::true_relation;
use proptest::prelude::*;

type P = [f64; 2];

/// A truth in a general frame: o, p, q, i, errors (units of ε) for op, oq,
/// pq, oi, pi, qi, and the theorem.
#[derive(Debug, Clone, Copy)]
struct World {
    pts: [P; 4],
    eps: f64,
    errors: [f64; 6],
    theorem1: bool,
    slack: f64,
    /// Pairs given as intervals (same order as `errors`): `(w, t)` is
    /// `[d − t·w·ε, d + (1 − t)·w·ε]` around the true d; `None`: a reading.
    intervals: [Option<(f64, f64)>; 6],
}

fn world() -> impl Strategy<Value = World> {
    let pt = || (-30.0f64..30.0, -30.0f64..30.0).prop_map(|(x, y)| [x, y]);
    let err = || prop_oneof![Just(1.0), Just(-1.0), -1.0f64..=1.0];
    let iv = || {
        prop_oneof![
            3 => Just(None),
            1 => (0.0f64..4.0, prop_oneof![Just(0.0), Just(1.0), 0.0f64..1.0]).prop_map(Some),
        ]
    };
    (
        [pt(), pt(), pt(), pt()],
        prop_oneof![1 => Just(0.0), 8 => (-3.0f64..0.5).prop_map(|l| 10f64.powf(l))],
        [err(), err(), err(), err(), err(), err()],
        any::<bool>(),
        0.0f64..2.0,
        [iv(), iv(), iv(), iv(), iv(), iv()],
    )
        .prop_map(|(pts, eps, errors, theorem1, slack, intervals)| World {
            pts,
            eps,
            errors,
            theorem1,
            slack,
            intervals,
        })
}

impl World {
    /// The measured configuration for the labelling `[o, p, q, i]` (indices
    /// into `pts`), or `None` when d̂_op ≤ ε.
    fn config(&self, pts: &[P; 4], labels: [usize; 4]) -> Option<LocalConfig> {
        let [o, p, q, i] = labels.map(|k| pts[k]);
        // Errors belong to the unordered pair, so relabelling keeps them.
        let pair = |a: usize, b: usize| -> usize {
            match (a.min(b), a.max(b)) {
                (0, 1) => 0,
                (0, 2) => 1,
                (1, 2) => 2,
                (0, 3) => 3,
                (1, 3) => 4,
                _ => 5,
            }
        };
        let [lo, lp, lq, li] = labels;
        let m = |d: f64, a: usize, b: usize| {
            let k = pair(a, b);
            match self.intervals[k] {
                Some((w, t)) => Measurement::Interval([
                    (d - t * w * self.eps).max(0.0),
                    d + (1.0 - t) * w * self.eps,
                ]),
                None => Measurement::Reading((d + self.errors[k] * self.eps).abs()),
            }
        };
        let dqi = dist(q, i);
        let third = if self.theorem1 {
            // A valid lower bound, computed from the same labelled distance
            // so that it is symmetric in q and i.
            ThirdConstraint::RangeLower((dqi - self.slack * self.eps).max(0.0))
        } else {
            ThirdConstraint::Measured(m(dqi, lq, li))
        };
        LocalConfig::from_measurements(
            Some(self.eps),
            [
                m(dist(o, p), lo, lp),
                m(dist(o, q), lo, lq),
                m(dist(p, q), lp, lq),
                m(dist(o, i), lo, li),
                m(dist(p, i), lp, li),
            ],
            third,
        )
        .ok()
    }
}

/// How far each side is from flipping its exclusion (positive: excluded).
fn margins(cfg: &LocalConfig, d: &Decision) -> [f64; 2] {
    let one = |b: Option<DistanceBounds>| match b {
        None => f64::INFINITY,
        Some(b) => match (cfg.third, cfg.qi_band().unwrap()) {
            (ThirdConstraint::RangeLower(v), _) => v - b.max,
            (_, Some(qi)) => (qi.inner() - b.max).max(b.min - qi.outer()),
            (_, None) => unreachable!("Theorem 2 has a band"),
        },
    };
    [one(d.same), one(d.opposite)]
}

/// The band within which rounding or a different polygonization may move a
/// bound: 4τ (τ = ε/400, ε the widest band's half-width) plus 1e-9 of the
/// scale.
fn band(cfg: &LocalConfig) -> f64 {
    4.0 * cfg.resolution().unwrap() / 400.0 + 1e-9 * cfg.scale()
}

fn near_boundary(cfg: &LocalConfig, d: &Decision) -> bool {
    margins(cfg, d).iter().any(|m| m.abs() <= band(cfg))
}

fn decide(cfg: &LocalConfig) -> Decision {
    Exact::default().decide(cfg).expect("valid configuration")
}

fn close(a: Option<DistanceBounds>, b: Option<DistanceBounds>, k: f64, tol: f64) -> bool {
    match (a, b) {
        (None, None) => true,
        (Some(a), Some(b)) => (a.min * k - b.min).abs() <= tol && (a.max * k - b.max).abs() <= tol,
        _ => false,
    }
}

fn transform(pts: &[P; 4], th: f64, t: P, reflect: bool) -> [P; 4] {
    let (c, s) = (th.cos(), th.sin());
    pts.map(|z| {
        let y = if reflect { -z[1] } else { z[1] };
        [c * z[0] - s * y + t[0], s * z[0] + c * y + t[1]]
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(800), ..ProptestConfig::default() })]

    #[test]
    fn rigid_motions_do_not_change_verdicts(
        w in world(),
        th in 0.0f64..std::f64::consts::TAU,
        t in (-1e3f64..1e3, -1e3f64..1e3),
        reflect in any::<bool>(),
    ) {
        let labels = [0, 1, 2, 3];
        let Some(a) = w.config(&w.pts, labels) else { return Ok(()) };
        let moved = transform(&w.pts, th, [t.0, t.1], reflect);
        let Some(b) = w.config(&moved, labels) else { return Ok(()) };
        let (da, db) = (decide(&a), decide(&b));
        // The configurations differ only by rounding of the distances.
        let tol = band(&a) + 1e-9 * a.scale();
        prop_assert!(close(da.same, db.same, 1.0, tol) && close(da.opposite, db.opposite, 1.0, tol),
            "bounds moved: {da:?} vs {db:?}");
        if !near_boundary(&a, &da) && !near_boundary(&b, &db) {
            prop_assert_eq!(da.verdict, db.verdict, "{:?} vs {:?}", a, b);
        }
    }

    #[test]
    fn swapping_q_and_i_is_an_invariance(w in world()) {
        let Some(a) = w.config(&w.pts, [0, 1, 2, 3]) else { return Ok(()) };
        let Some(b) = w.config(&w.pts, [0, 1, 3, 2]) else { return Ok(()) };
        let (da, db) = (decide(&a), decide(&b));
        // Same side ⇔ same side, whichever of q and i is the reference.
        if !near_boundary(&a, &da) && !near_boundary(&b, &db) {
            prop_assert_eq!(da.verdict, db.verdict, "{:?} vs {:?}", da, db);
        }
        let tol = 1e-9 * a.scale();
        prop_assert!(close(da.same, db.same, 1.0, tol) && close(da.opposite, db.opposite, 1.0, tol),
            "{da:?} vs {db:?}");
    }

    #[test]
    fn swapping_o_and_p_never_contradicts(w in world()) {
        let Some(a) = w.config(&w.pts, [0, 1, 2, 3]) else { return Ok(()) };
        let Some(b) = w.config(&w.pts, [1, 0, 2, 3]) else { return Ok(()) };
        let (va, vb) = (decide(&a).verdict, decide(&b).verdict);
        let contradict = matches!((va, vb), (Verdict::Same, Verdict::Opposite) | (Verdict::Opposite, Verdict::Same));
        prop_assert!(!contradict, "{va:?} vs {vb:?} for {:?}", w);
        // Both sound: a decided verdict is the truth.
        if let Some(t) = true_relation(&w.pts, [0, 1, 2], 3) {
            for v in [va, vb] {
                if v.is_decided() {
                    prop_assert_eq!(v, t);
                }
            }
        }
    }

    #[test]
    fn scaling_scales_the_bounds(
        w in world(),
        k in prop_oneof![Just(2.0), Just(0.5), Just(1024.0), 1e-2f64..1e2],
    ) {
        let Some(a) = w.config(&w.pts, [0, 1, 2, 3]) else { return Ok(()) };
        let mut b = a;
        let scaled = |m: Measurement| match m {
            Measurement::Reading(v) => Measurement::Reading(v * k),
            Measurement::Interval([lo, hi]) => Measurement::Interval([lo * k, hi * k]),
        };
        b.eps = a.eps.map(|e| e * k);
        for v in [&mut b.op, &mut b.oq, &mut b.pq, &mut b.oi, &mut b.pi] {
            *v = scaled(*v);
        }
        b.third = match a.third {
            ThirdConstraint::Measured(v) => ThirdConstraint::Measured(scaled(v)),
            ThirdConstraint::RangeLower(v) => ThirdConstraint::RangeLower(v * k),
        };
        if b.validate().is_err() {
            return Ok(());
        }
        let (da, db) = (decide(&a), decide(&b));
        let tol = band(&a) * k + 1e-9 * b.scale();
        prop_assert!(close(da.same, db.same, k, tol) && close(da.opposite, db.opposite, k, tol),
            "k = {k}: {da:?} vs {db:?}");
        if !near_boundary(&a, &da) && !near_boundary(&b, &db) {
            prop_assert_eq!(da.verdict, db.verdict);
        }
    }
}

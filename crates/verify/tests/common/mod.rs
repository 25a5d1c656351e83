//! Strategies shared by the property tests.
#![allow(dead_code)]

use afala_core::point::dist;
use afala_core::{LocalConfig, Measurement, ThirdConstraint};
use proptest::prelude::*;

/// A true local configuration (o at the origin, p on +x, q with y > 0, i
/// anywhere) with errors in units of ε and the q–i constraint.
#[derive(Debug, Clone, Copy)]
pub struct TruthCase {
    pub eps: f64,
    pub p: [f64; 2],
    pub q: [f64; 2],
    pub i: [f64; 2],
    /// Errors of op, oq, pq, oi, pi, qi in units of ε (each in [−1, 1]).
    pub errors: [f64; 6],
    /// Theorem 1 (no q–i edge) with D_qi = |q − i| − slack·ε − 1e-9·scale.
    pub theorem1: bool,
    pub slack: f64,
    /// Fields given as intervals instead of readings: `(w, t)`
    /// is the interval `[d − t·w·ε, d + (1 − t)·w·ε]` around the true d, of
    /// width w·ε (w ∈ [0, 4], so up to twice a reading's) with the truth at
    /// the fraction t of it (often an end: t ∈ {0, 1}). `None`: a reading.
    pub intervals: [Option<(f64, f64)>; 6],
    /// Leave `eps` out when every measured field is an interval.
    pub drop_eps: bool,
}

impl TruthCase {
    /// The measured configuration (`None` when d̂_op ≤ ε).
    pub fn config(&self) -> Option<LocalConfig> {
        let o = [0.0, 0.0];
        let m = |d: f64, k: usize| match self.intervals[k] {
            Some((w, t)) => Measurement::Interval([
                (d - t * w * self.eps).max(0.0),
                d + (1.0 - t) * w * self.eps,
            ]),
            None => Measurement::Reading((d + self.errors[k] * self.eps).abs()),
        };
        let dqi = dist(self.q, self.i);
        let third = if self.theorem1 {
            let scale = dqi.max(dist(o, self.p));
            let big_d = dqi - self.slack * self.eps - 1e-9 * scale;
            ThirdConstraint::RangeLower(big_d.max(0.0))
        } else {
            ThirdConstraint::Measured(m(dqi, 5))
        };
        let measured = if self.theorem1 { 5 } else { 6 };
        let all_intervals = self.intervals[..measured].iter().all(Option::is_some);
        let eps = (!(self.drop_eps && all_intervals)).then_some(self.eps);
        LocalConfig::from_measurements(
            eps,
            [
                m(dist(o, self.p), 0),
                m(dist(o, self.q), 1),
                m(dist(self.p, self.q), 2),
                m(dist(o, self.i), 3),
                m(dist(self.p, self.i), 4),
            ],
            third,
        )
        .ok()
    }

    /// Positions [o, p, q, i].
    pub fn positions(&self) -> [[f64; 2]; 4] {
        [[0.0, 0.0], self.p, self.q, self.i]
    }
}

/// An error in units of ε: pinned at ±1 half the time.
pub fn unit_error() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(1.0),
        Just(-1.0),
        Just(0.0),
        -1.0f64..=1.0,
        -1.0f64..=1.0
    ]
}

/// ε: log-uniform in [1e-3, 5], sometimes exactly 0.
pub fn eps() -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(0.0),
        12 => (-3.0f64..0.7).prop_map(|l| 10f64.powf(l)),
    ]
}

/// An angle in (0, π), sometimes nearly 0 or π (near-collinear with o–p).
fn angle() -> impl Strategy<Value = f64> {
    let pi = std::f64::consts::PI;
    prop_oneof![
        6 => 0.01f64..(pi - 0.01),
        1 => 1e-9f64..1e-2,
        1 => (1e-9f64..1e-2).prop_map(move |a| pi - a),
    ]
}

/// How the six fields are given: all readings (half the cases), or each
/// field independently a reading or an interval around the truth.
fn intervals() -> impl Strategy<Value = ([Option<(f64, f64)>; 6], bool)> {
    let one = || {
        prop_oneof![
            2 => Just(None),
            1 => (0.0f64..4.0, 0.0f64..1.0).prop_map(Some),
            1 => (0.0f64..4.0, prop_oneof![Just(0.0), Just(1.0)]).prop_map(Some),
        ]
    };
    prop_oneof![
        1 => Just(([None; 6], false)),
        1 => ([one(), one(), one(), one(), one(), one()], any::<bool>()),
    ]
}

pub fn truth_case() -> impl Strategy<Value = TruthCase> {
    (
        eps(),
        3.0f64..40.0,
        (angle(), 1.0f64..45.0),
        (angle(), 1.0f64..45.0, any::<bool>()),
        [
            unit_error(),
            unit_error(),
            unit_error(),
            unit_error(),
            unit_error(),
            unit_error(),
        ],
        any::<bool>(),
        0.0f64..3.0,
        intervals(),
    )
        .prop_map(
            |(
                eps,
                op,
                (aq, rq),
                (ai, ri, below),
                errors,
                theorem1,
                slack,
                (intervals, drop_eps),
            )| {
                let si = if below { -1.0 } else { 1.0 };
                TruthCase {
                    eps,
                    p: [op, 0.0],
                    q: [rq * aq.cos(), rq * aq.sin()],
                    i: [ri * ai.cos(), si * ri * ai.sin()],
                    errors,
                    theorem1,
                    slack,
                    intervals,
                    drop_eps,
                }
            },
        )
        .prop_filter("d̂_op must exceed ε", |c| c.config().is_some())
}

/// Measurements not derived from any truth (often inconsistent).
pub fn free_config() -> impl Strategy<Value = LocalConfig> {
    (
        eps(),
        1.0f64..40.0,
        [0.0f64..50.0, 0.0f64..50.0, 0.0f64..50.0, 0.0f64..50.0],
        any::<bool>(),
        0.0f64..60.0,
    )
        .prop_filter_map("valid", |(eps, op, d, theorem1, third)| {
            let third = if theorem1 {
                ThirdConstraint::RangeLower(third)
            } else {
                ThirdConstraint::qi(third)
            };
            LocalConfig::new(eps, op, d[0], d[1], d[2], d[3], third).ok()
        })
}

/// Near-tangent configurations: for q and for i, the two measured circles
/// barely meet (d_o + d_p ≈ op, or |d_o − d_p| ≈ op) within a few ε, where
/// regions are thin slivers along the axis and snapping matters most.
pub fn tangent_config() -> impl Strategy<Value = LocalConfig> {
    let one = || (0.05f64..0.95, -2.5f64..1.0, any::<bool>());
    (
        (-3.0f64..0.5).prop_map(|l| 10f64.powf(l)),
        5.0f64..40.0,
        one(),
        one(),
        any::<bool>(),
        0.0f64..1.0,
    )
        .prop_filter_map("valid", |(eps, op, q, i, theorem1, t)| {
            let pair = |(frac, slack, outer): (f64, f64, bool)| {
                let d_o = frac * op;
                let d_p = if outer {
                    op - d_o + slack * eps
                } else {
                    d_o + op + slack * eps
                };
                (d_o, d_p.max(0.0))
            };
            let (q, i) = (pair(q), pair(i));
            let third = if theorem1 {
                ThirdConstraint::RangeLower(t * 2.0 * op)
            } else {
                ThirdConstraint::qi(t * 2.0 * op)
            };
            LocalConfig::new(eps, op, q.0, q.1, i.0, i.1, third).ok()
        })
}

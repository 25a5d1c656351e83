//! The fuzz harness of the joint criterion (`fuzz/fuzz_targets/joint_check.rs`,
//! and the committed corpus in `tests/fuzz_corpus.rs`): a true
//! configuration of o, p, q, i and up to four w read from the bytes, each
//! measured within its band (the error's share of ε from the bytes, pinned
//! at ±ε included), pairs farther than the range r given only D ≤ their
//! distance. [`Joint`] must not panic and must never exclude the true side
//! nor call valid measurements inconsistent. Raw values (NaN, ∞, huge)
//! reach the validation, which must reject them without panicking.

use afala_core::criterion::{Joint, JointNeighbor};
use afala_core::point::dist;
use afala_core::{ConfigError, LocalConfig, Measurement, ThirdConstraint, Verdict};

use crate::harness::Floats;

/// A true joint problem in the frame of (o, p): o = (0, 0), p = (`op`, 0),
/// q, i and the localized `ws`, with the range `r`.
pub struct TrueJoint<'a> {
    /// The true d_op.
    pub op: f64,
    /// q's true position.
    pub q: [f64; 2],
    /// i's true position.
    pub i: [f64; 2],
    /// The true positions of the w.
    pub ws: &'a [[f64; 2]],
    /// Pairs within `r` are measured, farther ones given only D.
    pub r: f64,
}

impl TrueJoint<'_> {
    /// Its configuration and neighbours: every distance the truth's, told
    /// through `m` (pairs o–w and p–w always, q–i, q–w and w–i within `r`),
    /// a farther pair as `RangeLower(lower(d))`. `m` is called in a fixed
    /// order (q–i; per w: o, p, q, i; then op, oq, pq, oi, pi), so a caller
    /// drawing errors from a sequence is reproducible.
    pub fn measure(
        &self,
        eps: Option<f64>,
        m: &mut dyn FnMut(f64) -> Measurement,
        lower: &dyn Fn(f64) -> f64,
    ) -> (Result<LocalConfig, ConfigError>, Vec<JointNeighbor>) {
        let (o, p, q, i) = ([0.0, 0.0], [self.op, 0.0], self.q, self.i);
        let pair = |a: [f64; 2], b: [f64; 2], m: &mut dyn FnMut(f64) -> Measurement| {
            let d = dist(a, b);
            if d <= self.r {
                ThirdConstraint::Measured(m(d))
            } else {
                ThirdConstraint::RangeLower(lower(d))
            }
        };
        let third = pair(q, i, m);
        let neighbors: Vec<JointNeighbor> = self
            .ws
            .iter()
            .map(|&w| JointNeighbor {
                ow: m(dist(o, w)),
                pw: m(dist(p, w)),
                qw: pair(q, w, m),
                wi: pair(w, i, m),
            })
            .collect();
        let fields = [
            m(self.op),
            m(dist(o, q)),
            m(dist(p, q)),
            m(dist(o, i)),
            m(dist(p, i)),
        ];
        (
            LocalConfig::from_measurements(eps, fields, third),
            neighbors,
        )
    }
}

/// A true problem read from fuzz bytes: ε, the range r, d_op, q (above
/// line o–p), i, up to four further nodes, and the errors' shares of ε
/// (the layout `joint_check` and `patch_check` share).
pub struct FuzzTruth {
    /// The error bound.
    pub eps: f64,
    /// Pairs within it are measured.
    pub r: f64,
    /// The true d_op.
    pub op: f64,
    /// q's true position.
    pub q: [f64; 2],
    /// i's true position.
    pub i: [f64; 2],
    /// The further nodes' true positions.
    pub ws: Vec<[f64; 2]>,
    errs: Vec<f64>,
    next: usize,
}

impl FuzzTruth {
    /// Reads the problem from `data` (missing bytes read as the
    /// harness's defaults).
    pub fn read(data: &[u8]) -> Self {
        let mut f = Floats::new(data);
        // Values of the plausible kind are in [0, 64): map them to the frame.
        let coord = |f: &mut Floats| f.next_f64() - 32.0;
        let eps = f.next_f64() / 16.0;
        let r = 5.0 + f.next_f64();
        let op = f.next_f64();
        let q = [coord(&mut f), coord(&mut f).abs()];
        let i = [coord(&mut f), coord(&mut f)];
        let count = (f.next_f64().abs() as usize) % 5;
        let ws = (0..count).map(|_| [coord(&mut f), coord(&mut f)]).collect();
        let errs = (0..48).map(|_| f.next_f64() / 32.0 - 1.0).collect();
        Self {
            eps,
            r,
            op,
            q,
            i,
            ws,
            errs,
            next: 0,
        }
    }

    /// The next reading of the true distance `d`, within ±ε of it. A
    /// non-finite error share (raw bytes) counts as 0: the reading must
    /// stay within its band of the truth, or the truth is no longer a
    /// witness (fuzz finding 8: NaN made a reading 0).
    pub fn reading(&mut self, d: f64) -> Measurement {
        let e = self.errs.get(self.next).copied().unwrap_or(0.0);
        let e = if e.is_finite() {
            e.clamp(-1.0, 1.0)
        } else {
            0.0
        };
        self.next += 1;
        Measurement::Reading((d + self.eps * e).max(0.0))
    }

    /// Whether the truth defines i's side clearly (a point on line o–p or
    /// o = p has both sides) and the values are of plausible size.
    pub fn plausible(&self) -> bool {
        let finite_ws = self.ws.iter().flatten().all(|v| v.is_finite());
        self.eps.is_finite()
            && finite_ws
            && self.op > 2.0 * self.eps
            && self.q[1] > 1e-6
            && self.i[1].abs() > 1e-6
    }

    /// The verdict that would contradict the truth.
    pub fn wrong(&self) -> Verdict {
        if self.i[1] > 0.0 {
            Verdict::Opposite
        } else {
            Verdict::Same
        }
    }
}

/// See the module docs.
pub fn joint_check(data: &[u8]) {
    let mut t = FuzzTruth::read(data);
    let (eps, r, op, q, i, ws) = (t.eps, t.r, t.op, t.q, t.i, t.ws.clone());
    let mut m = |d: f64| t.reading(d);
    let truth = TrueJoint {
        op,
        q,
        i,
        ws: &ws,
        r,
    };
    let (cfg, neighbors) = truth.measure(Some(eps), &mut m, &|d| d);
    let Ok(cfg) = cfg else {
        return;
    };
    let Ok(d) = Joint::default().decide(&cfg, &neighbors) else {
        return;
    };
    if t.plausible() {
        let wrong = t.wrong();
        assert_ne!(d.verdict, wrong, "{cfg:?} {neighbors:?}");
        assert_ne!(d.verdict, Verdict::Inconsistent, "{cfg:?} {neighbors:?}");
    }
}

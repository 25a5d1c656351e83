//! The fuzz harness of the patch criterion (`fuzz/fuzz_targets/patch_check.rs`,
//! and the committed corpus in `tests/fuzz_corpus.rs`): the bytes read as
//! by [`joint_check`](crate::joint_harness::joint_check) (ε, r, d_op, q, i,
//! up to four further nodes, the errors' shares of ε), the further nodes
//! made the patch's members (measured to o and to p when within r, to o
//! at least), every pair among q, i and them measured within r and given
//! only D ≤ their distance beyond it. [`Propagation`] must not panic and
//! must never exclude the true side nor call valid measurements
//! inconsistent. Raw values (NaN, ∞, huge) reach the validation, which
//! must reject them without panicking.

use afala_core::criterion::{Patch, PatchLink, PatchNode, Propagation};
use afala_core::point::dist;
use afala_core::{LocalConfig, Measurement, ThirdConstraint, Verdict};

use crate::joint_harness::FuzzTruth;

/// See the module docs.
pub fn patch_check(data: &[u8]) {
    let mut t = FuzzTruth::read(data);
    let (eps, r, op, q, i, ws) = (t.eps, t.r, t.op, t.q, t.i, t.ws.clone());
    let mut m = |d: f64| t.reading(d);
    let (o, p) = ([0.0, 0.0], [op, 0.0]);
    let pair = |a: [f64; 2], b: [f64; 2], m: &mut dyn FnMut(f64) -> Measurement| {
        let d = dist(a, b);
        if d <= r {
            ThirdConstraint::Measured(m(d))
        } else {
            ThirdConstraint::RangeLower(d)
        }
    };
    let third = pair(q, i, &mut m);
    let mut patch = Patch::default();
    for &w in &ws {
        let near_p = dist(p, w) <= r;
        let at_o = dist(o, w) <= r || !near_p;
        patch.nodes.push(PatchNode {
            o: at_o.then(|| m(dist(o, w))),
            p: near_p.then(|| m(dist(p, w))),
        });
    }
    let all: Vec<[f64; 2]> = [q, i].into_iter().chain(ws.iter().copied()).collect();
    for a in 0..all.len() {
        for b in (a + 1).max(2)..all.len() {
            let reach = pair(all[a], all[b], &mut m);
            patch.links.push(PatchLink { a, b, reach });
        }
    }
    let fields = [
        m(op),
        m(dist(o, q)),
        m(dist(p, q)),
        m(dist(o, i)),
        m(dist(p, i)),
    ];
    let Ok(cfg) = LocalConfig::from_measurements(Some(eps), fields, third) else {
        return;
    };
    let Ok(verdict) = Propagation::default().decide(&cfg, &patch) else {
        return;
    };
    if t.plausible() {
        let wrong = t.wrong();
        assert_ne!(verdict, wrong, "{cfg:?} {patch:?}");
        assert_ne!(verdict, Verdict::Inconsistent, "{cfg:?} {patch:?}");
    }
}

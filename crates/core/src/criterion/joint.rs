//! [`Joint`]: Theorems 1–2 extended to other nodes w at once
//! (docs/geometry.md §9).
//!
//! In the frame of (o, p) with q above, each w linked to o and p (localized
//! or not: nothing here reads an estimate of w) lies in `R_w^± = Ring(o, b_ow) ∩ SR(S, b_pw) ∩ H^±`; its measurement to
//! q (a band, or `D_qw` when they are not linked) cuts each half
//! ([`Region::within_reach`]), and the two cut halves constrain i through
//! its own measurement to w. A side s of i is excluded when
//! `R_i^s ∩ C_q` (i's region cut by q) has, for some w, no point at an
//! admissible distance from either cut half of w: every region is an outer
//! approximation and every cut keeps all feasible points, so the true side
//! is never excluded while every measurement is within its band.

use std::sync::Arc;

use afala_geom::{DistanceBounds, Reach, Region, Tolerance};
use serde::{Deserialize, Serialize};

use super::joint_cache::{HalvesKey, SidesKey, reach_bits, tolerance_bits};
use super::{Exact, JointCache, RegionCache, reach, reach_width};
use crate::{ConfigError, LocalConfig, Measurement, MeasurementError, ThirdConstraint, Verdict};

/// What is known of one node w linked to o and p: its measured
/// distances to o and p, and to q and to i (each measured, or the
/// bi-boundary lower bound D when the pair is not linked).
///
/// ```
/// use afala_core::criterion::JointNeighbor;
/// use afala_core::ThirdConstraint;
/// let w = JointNeighbor {
///     ow: 12.0.into(), pw: 16.0.into(),
///     qw: ThirdConstraint::qi(5.6), wi: ThirdConstraint::RangeLower(20.0),
/// };
/// assert_eq!(serde_json::to_string(&w).unwrap(),
///     r#"{"ow":12.0,"pw":16.0,"qw":{"qi":5.6},"wi":{"range_lower":20.0}}"#);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct JointNeighbor {
    /// d_ow: o to w.
    pub ow: Measurement,
    /// d_pw: p to w.
    pub pw: Measurement,
    /// q to w: measured, or `RangeLower(D_qw)`.
    pub qw: ThirdConstraint,
    /// w to i: measured, or `RangeLower(D_wi)`.
    pub wi: ThirdConstraint,
}

impl JointNeighbor {
    /// Checks every field as [`LocalConfig::validate`] checks its own: a
    /// finite, non-negative value, an ordered interval, a reading only with
    /// `eps`. A NaN D would otherwise make its cut empty and look like a
    /// certified exclusion.
    fn validate(&self, index: usize, eps: Option<f64>) -> Result<(), ConfigError> {
        let third = |c: ThirdConstraint| match c {
            ThirdConstraint::Measured(m) => m.band(eps).map(|_| ()),
            ThirdConstraint::RangeLower(d) => Measurement::Reading(d).validate(),
        };
        let fields: [(&'static str, Result<(), MeasurementError>); 4] = [
            ("ow", self.ow.band(eps).map(|_| ())),
            ("pw", self.pw.band(eps).map(|_| ())),
            ("qw", third(self.qw)),
            ("wi", third(self.wi)),
        ];
        for (field, r) in fields {
            r.map_err(|error| ConfigError::Neighbor {
                index,
                field,
                error,
            })?;
        }
        Ok(())
    }
}

/// A joint decision: the verdict, and which neighbours excluded the side
/// (indices into the neighbours given; `None` and empty unless decided).
#[derive(Debug, Clone, PartialEq)]
pub struct JointDecision {
    /// `Same` or `Opposite` when one side is excluded, `Inconsistent` when
    /// both are, else `Ambiguous`.
    pub verdict: Verdict,
    /// The neighbour whose constraint excluded the other side.
    pub by: Option<usize>,
    /// The neighbours whose cuts, in this order, came before `by`'s
    /// (the chain, [`Joint::chain`]); empty when `by` alone excluded it.
    pub chain: Vec<usize>,
}

/// The joint certified test (run where [`Exact`] is ambiguous).
///
/// ```
/// use afala_core::criterion::{Criterion, Exact, Joint, JointNeighbor};
/// use afala_core::{LocalConfig, ThirdConstraint, Verdict};
/// // o = (0, 0), p = (20, 0), q = (10, 12), i = (14, ±6) and w = (4, ±9).
/// // q cannot tell i's side (|q − i| is 7.2 above, 18.4 below, and q–i is
/// // not linked, D = 4), but w is measured 6.7 from q, so above; and i is
/// // measured 10.4 from w: only i above is.
/// let d = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
/// let (o, p, q, i, w) = ([0.0, 0.0], [20.0, 0.0], [10.0, 12.0], [14.0, 6.0], [4.0, 9.0]);
/// let eps = 0.1;
/// let cfg = LocalConfig::new(eps, 20.0, d(o, q), d(p, q), d(o, i), d(p, i),
///     ThirdConstraint::RangeLower(4.0))?;
/// assert_eq!(Exact::default().decide(&cfg)?.verdict, Verdict::Ambiguous);
/// let w = JointNeighbor { ow: d(o, w).into(), pw: d(p, w).into(),
///     qw: ThirdConstraint::qi(d(q, w)), wi: ThirdConstraint::qi(d(w, i)) };
/// let joint = Joint::default().decide(&cfg, &[w])?;
/// assert_eq!((joint.verdict, joint.by), (Verdict::Same, Some(0)));
/// # Ok::<(), afala_core::ConfigError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Joint {
    /// Polygonization tolerance of every region and cut.
    pub tolerance: Tolerance,
    /// Whether a side no single w excludes is also cut by the neighbours
    /// in turn (the chain): i's region is cut by each w one of whose
    /// halves the region already through the other half, and
    /// the side is excluded when the cut region is empty or excludes both
    /// halves of a later w. Default true (docs/geometry.md §9,
    /// docs/coverage.md "The chain of joint neighbours").
    pub chain: bool,
}

impl Default for Joint {
    /// The fine tolerance of [`Exact`] (τ = ε/400).
    fn default() -> Self {
        Self {
            tolerance: Tolerance::default(),
            chain: true,
        }
    }
}

impl Joint {
    /// Decides i's side from `cfg` (o, p, q, i) and the neighbours `ws`.
    ///
    /// # Errors
    /// [`ConfigError`] when `cfg` or a neighbour's measurement is invalid.
    pub fn decide(
        &self,
        cfg: &LocalConfig,
        ws: &[JointNeighbor],
    ) -> Result<JointDecision, ConfigError> {
        self.decide_with(cfg, ws, None)
    }

    /// As [`Joint::decide`], taking R_q, i's cut regions and every w's cut
    /// halves from `cache` when it holds them and leaving there what it
    /// builds ([`JointCache`]): the same decision, bit for bit.
    ///
    /// # Errors
    /// See [`Joint::decide`].
    pub fn decide_cached(
        &self,
        cfg: &LocalConfig,
        ws: &[JointNeighbor],
        cache: &mut JointCache,
    ) -> Result<JointDecision, ConfigError> {
        self.decide_with(cfg, ws, Some(cache))
    }

    fn decide_with(
        &self,
        cfg: &LocalConfig,
        ws: &[JointNeighbor],
        mut cache: Option<&mut JointCache>,
    ) -> Result<JointDecision, ConfigError> {
        cfg.validate()?;
        for (index, w) in ws.iter().enumerate() {
            w.validate(index, cfg.eps)?;
        }
        let tolerance = self.tolerance;
        let exact = Exact::with_tolerance(tolerance);
        let s = cfg.band(cfg.op)?;
        let q_bands = [s, cfg.band(cfg.oq)?, cfg.band(cfg.pq)?];
        let q_key = RegionCache::key(q_bands, [s.inner(), s.outer()], tolerance);
        let build_rq = || exact.region_on(cfg, cfg.oq, cfg.pq, s);
        let owned_rq;
        let rq = match cache.as_deref_mut() {
            Some(c) => c.rq.get_or_build(q_key, build_rq)?.clone(),
            None => {
                owned_rq = build_rq()?;
                owned_rq
            }
        };
        if rq.is_empty() {
            let verdict = Verdict::Inconsistent;
            return Ok(JointDecision {
                verdict,
                by: None,
                chain: Vec::new(),
            });
        }
        // Each set is polygonized at the widest band of the measurements
        // it is built from (any width gives an outer approximation; this
        // one makes the set a function of those measurements alone, so it
        // can be cached and re-checked with fewer neighbours).
        let q_width = q_bands.iter().fold(0.0f64, |a, b| a.max(b.half_width()));
        let qi = reach(cfg, cfg.third)?;
        let build_sides = || -> Result<[Region; 2], ConfigError> {
            let width = cfg.resolution()?;
            let ri = exact.region_on(cfg, cfg.oi, cfg.pi, s)?;
            Ok(ri.within_reach_and_mirrored(&rq, qi, tolerance, width))
        };
        let sides = match cache.as_deref_mut() {
            Some(c) => {
                let mut key: SidesKey = [0; 21];
                for (k, m) in [cfg.op, cfg.oq, cfg.pq, cfg.oi, cfg.pi]
                    .into_iter()
                    .enumerate()
                {
                    key[3 * k..3 * k + 3].copy_from_slice(&cfg.band(m)?.to_bits());
                }
                key[15..19].copy_from_slice(&reach_bits(qi));
                key[19..21].copy_from_slice(&tolerance_bits(tolerance));
                c.sides(key, build_sides)?
            }
            None => Arc::new(build_sides()?),
        };
        let mut by: [Option<usize>; 2] = [None, None];
        let mut all_halves: Vec<(Arc<[Region; 2]>, Reach, f64)> = Vec::new();
        // Per side, the first w with one half left: the chain's first cut
        // (before it every w has both halves left and changes nothing).
        let mut first_cut: [Option<usize>; 2] = [None, None];
        for (k, w) in ws.iter().enumerate() {
            if by.iter().all(Option::is_some) {
                break;
            }
            let (ow, pw) = (cfg.band(w.ow)?, cfg.band(w.pw)?);
            let (qw, wi) = (reach(cfg, w.qw)?, reach(cfg, w.wi)?);
            let build_halves = || -> Result<[Region; 2], ConfigError> {
                let width = q_width
                    .max(ow.half_width())
                    .max(pw.half_width())
                    .max(reach_width(qw));
                let upper = exact.region_on(cfg, w.ow, w.pw, s)?;
                Ok(upper.within_reach_and_mirrored(&rq, qw, tolerance, width))
            };
            let halves = match cache.as_deref_mut() {
                Some(c) => {
                    let mut key: HalvesKey = [0; 23];
                    key[..13].copy_from_slice(&q_key);
                    key[13..16].copy_from_slice(&ow.to_bits());
                    key[16..19].copy_from_slice(&pw.to_bits());
                    key[19..23].copy_from_slice(&reach_bits(qw));
                    c.halves(key, build_halves)?
                }
                None => Arc::new(build_halves()?),
            };
            for (side, r) in sides.iter().enumerate() {
                if by[side].is_some() {
                    continue;
                }
                let open = halves
                    .iter()
                    .filter(|h| DistanceBounds::meet(r, h, wi))
                    .count();
                match open {
                    0 => by[side] = Some(k),
                    1 => {
                        first_cut[side].get_or_insert(k);
                    }
                    _ => {}
                }
            }
            if self.chain {
                let width = q_width
                    .max(ow.half_width())
                    .max(pw.half_width())
                    .max(reach_width(qw))
                    .max(reach_width(wi));
                all_halves.push((halves, wi, width));
            }
        }
        let mut chain: [Vec<usize>; 2] = [Vec::new(), Vec::new()];
        if self.chain {
            for side in 0..2 {
                if let (None, Some(first)) = (by[side], first_cut[side])
                    && !sides[side].is_empty()
                {
                    (by[side], chain[side]) =
                        cut_in_turn(&sides[side], &all_halves, first, tolerance);
                }
            }
        }
        // An empty cut side is excluded by q itself (the single test may
        // have missed it only through its looser bounds).
        let excluded = [0, 1].map(|side| sides[side].is_empty() || by[side].is_some());
        let verdict = Verdict::from_exclusions(excluded[0], excluded[1]);
        let excluded_side = match verdict {
            Verdict::Same => Some(1),
            Verdict::Opposite => Some(0),
            Verdict::Inconsistent | Verdict::Ambiguous => None,
        };
        Ok(match excluded_side {
            Some(side) => JointDecision {
                verdict,
                by: by[side],
                chain: std::mem::take(&mut chain[side]),
            },
            None => JointDecision {
                verdict,
                by: None,
                chain: Vec::new(),
            },
        })
    }
}

/// The chain on one side: `region` (i's region on it, cut by q) cut in
/// turn by each neighbour, given as its two cut halves, i's constraint to
/// it and the width to polygonize at. A neighbour whose halves the region
/// both excludes excludes the side (returned, with the neighbours cut by
/// before it); one with a single half left cuts the region through that
/// half (the true w is in it, and the true i within reach of the true w,
/// so the cut keeps the true i); one with both left is passed over.
/// The neighbours before `first` are passed over: the caller found both
/// halves of each left for `region` itself.
fn cut_in_turn(
    region: &Region,
    halves: &[(Arc<[Region; 2]>, Reach, f64)],
    first: usize,
    tolerance: Tolerance,
) -> (Option<usize>, Vec<usize>) {
    let mut r = region.clone();
    let mut cuts = Vec::new();
    for (k, (halves, wi, width)) in halves.iter().enumerate().skip(first) {
        let open: Vec<&Region> = halves
            .iter()
            .filter(|h| DistanceBounds::meet(&r, h, *wi))
            .collect();
        match open.as_slice() {
            [] => return (Some(k), cuts),
            [h] => {
                r = r.within_reach(h, *wi, tolerance, *width);
                if r.is_empty() {
                    return (Some(k), cuts);
                }
                cuts.push(k);
            }
            _ => {}
        }
    }
    (None, Vec::new())
}

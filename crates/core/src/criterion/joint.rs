//! [`Joint`]: Theorems 1–2 extended to other localized nodes w at once
//! (issue #11, docs/geometry.md §9).
//!
//! In the frame of (o, p) with q above, each localized w linked to o and p
//! lies in `R_w^± = Ring(o, b_ow) ∩ SR(S, b_pw) ∩ H^±`; its measurement to
//! q (a band, or `D_qw` when they are not linked) cuts each half
//! ([`Region::within_reach`]), and the two cut halves constrain i through
//! its own measurement to w. A side s of i is excluded when
//! `R_i^s ∩ C_q` (i's region cut by q) has, for some w, no point at an
//! admissible distance from either cut half of w: every region is an outer
//! approximation and every cut keeps all feasible points, so the true side
//! is never excluded while every measurement is within its band.

use afala_geom::{DistanceBounds, Reach, Region, Tolerance};
use serde::{Deserialize, Serialize};

use super::Exact;
use crate::{ConfigError, LocalConfig, Measurement, MeasurementError, ThirdConstraint, Verdict};

/// What is known of one localized node w linked to o and p: its measured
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

/// A joint decision: the verdict, and which neighbour excluded the side
/// (an index into the neighbours given; `None` unless decided).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointDecision {
    /// `Same` or `Opposite` when one side is excluded, `Inconsistent` when
    /// both are, else `Ambiguous`.
    pub verdict: Verdict,
    /// The neighbour whose constraint excluded the other side.
    pub by: Option<usize>,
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
}

impl Default for Joint {
    /// The fine tolerance of [`Exact`] (τ = ε/400).
    fn default() -> Self {
        Self {
            tolerance: Tolerance::default(),
        }
    }
}

/// The constraint a pair's knowledge puts on its distance.
fn reach(cfg: &LocalConfig, c: ThirdConstraint) -> Result<Reach, ConfigError> {
    Ok(match c {
        ThirdConstraint::Measured(m) => Reach::Band(cfg.band(m)?),
        ThirdConstraint::RangeLower(d) => Reach::AtLeast(d),
    })
}

/// True when no distance in `bounds` satisfies `reach` (`None`: empty).
fn excludes(bounds: Option<DistanceBounds>, reach: Reach) -> bool {
    bounds.is_none_or(|b| !reach.meets(b.min, b.max))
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
        cfg.validate()?;
        for (index, w) in ws.iter().enumerate() {
            w.validate(index, cfg.eps)?;
        }
        let exact = Exact::with_tolerance(self.tolerance);
        let (rq, ri) = exact.regions(cfg)?;
        let ambiguous = JointDecision {
            verdict: Verdict::Ambiguous,
            by: None,
        };
        if rq.is_empty() {
            return Ok(JointDecision {
                verdict: Verdict::Inconsistent,
                by: None,
            });
        }
        let mut width = cfg.resolution()?;
        for w in ws {
            for c in [w.qw, w.wi] {
                if let Reach::Band(b) = reach(cfg, c)? {
                    width = width.max(b.half_width());
                }
            }
            width = width.max(cfg.band(w.ow)?.half_width());
            width = width.max(cfg.band(w.pw)?.half_width());
        }
        let qi = reach(cfg, cfg.third)?;
        let cut =
            |r: &Region, from: &Region, c: Reach| r.within_reach(from, c, self.tolerance, width);
        let sides = [cut(&ri, &rq, qi), cut(&ri.mirrored(), &rq, qi)];
        let mut by: [Option<usize>; 2] = [None, None];
        let s = cfg.band(cfg.op)?;
        for (k, w) in ws.iter().enumerate() {
            if by.iter().all(Option::is_some) {
                break;
            }
            let (qw, wi) = (reach(cfg, w.qw)?, reach(cfg, w.wi)?);
            let upper = exact.region_on(cfg, w.ow, w.pw, s)?;
            let halves = [cut(&upper, &rq, qw), cut(&upper.mirrored(), &rq, qw)];
            for (side, r) in sides.iter().enumerate() {
                if by[side].is_none()
                    && halves
                        .iter()
                        .all(|h| excludes(DistanceBounds::between(r, h), wi))
                {
                    by[side] = Some(k);
                }
            }
        }
        // An empty cut side is excluded by q itself (the single test may
        // have missed it only through its looser bounds).
        let excluded = [0, 1].map(|side| sides[side].is_empty() || by[side].is_some());
        let verdict = Verdict::from_exclusions(excluded[0], excluded[1]);
        Ok(match verdict {
            Verdict::Same => JointDecision { verdict, by: by[1] },
            Verdict::Opposite => JointDecision { verdict, by: by[0] },
            Verdict::Inconsistent => JointDecision { verdict, by: None },
            Verdict::Ambiguous => ambiguous,
        })
    }
}

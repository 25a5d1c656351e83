//! The self-check of a layout, without ground truth: how many links have
//! an estimated length outside their measured interval (a reading ± ε, or
//! the link's own bound, [`link_band`]), the worst of them, and whether
//! the layout is *bent*: a layout no bounded-error truth could have, in a
//! region the check names.
//!
//! When every measurement is within its bound, the truth satisfies every
//! interval, so a layout close to the truth has every link near its
//! interval. Least squares fits the readings (the intervals' midpoints),
//! not the intervals, and leaves a small share of the links a little
//! outside; a fold or a wrong basin stretches the links across it by
//! several half-widths. The rule ([`BentRule`]) is the escalation's own
//! test ([`Escalation`](crate::solve::options::Escalation)'s `far`,
//! `slack` and `share`): a layout that fails it after the first solve is
//! solved again from another start, so a layout that still fails it at the
//! end has been retried and stayed bent. docs/accuracy.md ("The
//! self-check") measures the rule on good and bad seeds.
//!
//! The check reads positions only: a bent layout is a statement about the
//! estimates, never about a certified side, which no estimate decides.
//!
//! ```
//! use afala_core::network::{Edge, Network};
//! use afala_core::solve::self_check::SelfCheck;
//! // A right triangle read within ±0.1.
//! let e = |a, b, distance| Edge { a, b, distance };
//! let net = Network::new(3, 0.1, &[e(0, 1, 3.0), e(1, 2, 4.0), e(0, 2, 5.0)])?;
//! let truth = [Some([0.0, 0.0]), Some([3.0, 0.0]), Some([3.0, 4.0])];
//! let check = SelfCheck::of(&net, &truth);
//! assert_eq!((check.links, check.outside, check.bent), (3, 0, false));
//! assert!(check.worst.is_none());
//! // Node 2 pulled 1 unit down: 1–2 and 0–2 are several half-widths short.
//! let bent = [Some([0.0, 0.0]), Some([3.0, 0.0]), Some([3.0, 3.0])];
//! let check = SelfCheck::of(&net, &bent);
//! assert_eq!((check.outside, check.far, check.bent), (2, 2, true));
//! let worst = check.worst.unwrap();
//! assert_eq!((worst.a, worst.b), (1, 2));
//! assert!((worst.by - 0.9).abs() < 1e-12); // 3 against [3.9, 4.1]
//! assert_eq!(check.region, Some([[0.0, 0.0], [3.0, 3.0]]));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use serde::{Deserialize, Serialize};

use crate::network::{Network, NodeId, link_band};
use crate::point::{Point, dist};

/// When a layout is bent: some link is more than [`BentRule::far`]
/// half-widths outside its interval, or more than [`BentRule::share`] of
/// the links are more than [`BentRule::slack`] half-widths outside it.
///
/// ```
/// use afala_core::solve::options::Escalation;
/// use afala_core::solve::self_check::BentRule;
/// // The escalation's own test, so a bent layout was always retried.
/// let (rule, search) = (BentRule::default(), Escalation::default());
/// assert_eq!((rule.far, rule.slack, rule.share), (search.far, search.slack, search.share));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BentRule {
    /// Half-widths of slack no link may be beyond.
    pub far: f64,
    /// Half-widths of slack for the share test …
    pub slack: f64,
    /// … and the share of the links that may be beyond it.
    pub share: f64,
}

impl Default for BentRule {
    fn default() -> Self {
        let search = crate::solve::options::Escalation::default();
        Self {
            far: search.far,
            slack: search.slack,
            share: search.share,
        }
    }
}

/// A link whose estimated length is outside its interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OutsideLink {
    /// One end.
    pub a: NodeId,
    /// The other end.
    pub b: NodeId,
    /// Its estimated length |ẑ_a − ẑ_b|.
    pub length: f64,
    /// Its measured interval [lower, upper].
    pub interval: [f64; 2],
    /// How far the length is outside the interval (in length units).
    pub by: f64,
}

impl OutsideLink {
    /// How far outside, in half-widths of the interval (infinite for an
    /// exact reading).
    ///
    /// ```
    /// use afala_core::solve::self_check::OutsideLink;
    /// let link = OutsideLink { a: 0, b: 1, length: 3.3, interval: [2.9, 3.1], by: 0.2 };
    /// assert!((link.half_widths() - 2.0).abs() < 1e-12);
    /// ```
    pub fn half_widths(&self) -> f64 {
        let half = 0.5 * (self.interval[1] - self.interval[0]);
        if half > 0.0 {
            self.by / half
        } else {
            f64::INFINITY
        }
    }
}

/// The self-check of one layout (see the module documentation); the
/// default is the check of an empty layout.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct SelfCheck {
    /// Links whose both ends are placed.
    pub links: usize,
    /// … of which this many have a length outside their interval.
    pub outside: usize,
    /// `outside / links` (0 without links).
    pub share: f64,
    /// Links more than [`BentRule::far`] half-widths outside.
    pub far: usize,
    /// The link farthest outside in half-widths (`None` when none is).
    pub worst: Option<OutsideLink>,
    /// Whether the layout breaks the [`BentRule`].
    pub bent: bool,
    /// When bent: the bounding box [min, max] of the ends of the links
    /// that break the rule (those beyond `far`, else those beyond
    /// `slack`), in the layout's frame.
    pub region: Option<[Point; 2]>,
}

impl SelfCheck {
    /// The check of `est` against `net`'s intervals with the default
    /// [`BentRule`].
    pub fn of(net: &Network, est: &[Option<Point>]) -> SelfCheck {
        SelfCheck::with_rule(net, est, BentRule::default())
    }

    /// The check of `est` against `net`'s intervals with `rule`. A link
    /// whose measurement cannot be read as an interval, or with a
    /// non-finite end, counts as outside and far; a length within 10⁻⁹ of
    /// its interval (relative) counts as inside, so that an exact network
    /// solved to rounding shows none.
    ///
    /// ```
    /// use afala_core::network::{Edge, Network};
    /// use afala_core::solve::self_check::{BentRule, SelfCheck};
    /// let net = Network::new(2, 0.1, &[Edge { a: 0, b: 1, distance: 3.0 }])?;
    /// let est = [Some([0.0, 0.0]), Some([3.17, 0.0])];
    /// // 0.7 half-widths out: outside, not far, but one link in one is a large share.
    /// let check = SelfCheck::of(&net, &est);
    /// assert_eq!((check.outside, check.far, check.bent), (1, 0, true));
    /// let lenient = BentRule { share: 1.0, ..BentRule::default() };
    /// assert!(!SelfCheck::with_rule(&net, &est, lenient).bent);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn with_rule(net: &Network, est: &[Option<Point>], rule: BentRule) -> SelfCheck {
        let (mut links, mut outside, mut near, mut far) = (0, 0, 0, 0);
        let mut worst: Option<(f64, OutsideLink)> = None;
        let mut near_box = BoundingBox::default();
        let mut far_box = BoundingBox::default();
        for e in net.edges() {
            let (Some(Some(za)), Some(Some(zb))) = (est.get(e.a), est.get(e.b)) else {
                continue;
            };
            links += 1;
            let length = dist(*za, *zb);
            let (interval, by, half_widths) = match link_band(net, e.a, e.b) {
                Some(band) => {
                    let (lo, hi) = (band.inner(), band.outer());
                    let tol = 1e-9 * hi.max(1.0);
                    let by = if length < lo - tol {
                        lo - length
                    } else if length > hi + tol {
                        length - hi
                    } else if length.is_finite() {
                        0.0
                    } else {
                        f64::INFINITY
                    };
                    let half = band.half_width();
                    let widths = match (by > 0.0, half > 0.0) {
                        (false, _) => 0.0,
                        (true, true) => by / half,
                        (true, false) => f64::INFINITY,
                    };
                    ([lo, hi], by, widths)
                }
                None => ([e.distance, e.distance], f64::INFINITY, f64::INFINITY),
            };
            if by <= 0.0 {
                continue;
            }
            outside += 1;
            if half_widths > rule.slack {
                near += 1;
                near_box.add(*za);
                near_box.add(*zb);
            }
            if half_widths > rule.far {
                far += 1;
                far_box.add(*za);
                far_box.add(*zb);
            }
            if worst.is_none_or(|(w, _)| half_widths > w) {
                let link = OutsideLink {
                    a: e.a,
                    b: e.b,
                    length,
                    interval,
                    by,
                };
                worst = Some((half_widths, link));
            }
        }
        let share = |k: usize| {
            if links == 0 {
                0.0
            } else {
                k as f64 / links as f64
            }
        };
        let bent = far > 0 || share(near) > rule.share;
        let region = match (bent, far > 0) {
            (false, _) => None,
            (true, true) => far_box.corners(),
            (true, false) => near_box.corners(),
        };
        SelfCheck {
            links,
            outside,
            share: share(outside),
            far,
            worst: worst.map(|(_, link)| link),
            bent,
            region,
        }
    }
}

/// The bounding box of the finite points added to it.
#[derive(Debug, Clone, Copy, Default)]
struct BoundingBox(Option<[Point; 2]>);

impl BoundingBox {
    fn add(&mut self, [x, y]: Point) {
        if !(x.is_finite() && y.is_finite()) {
            return;
        }
        self.0 = Some(match self.0 {
            None => [[x, y], [x, y]],
            Some([lo, hi]) => [[lo[0].min(x), lo[1].min(y)], [hi[0].max(x), hi[1].max(y)]],
        });
    }

    fn corners(self) -> Option<[Point; 2]> {
        self.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::network::Edge;

    #[test]
    fn a_fold_names_its_region_and_a_good_layout_none() {
        // A strip of unit squares with diagonals, exact readings ± 0.05.
        let mut pts = Vec::new();
        for k in 0..10 {
            pts.push([k as f64, 0.0]);
            pts.push([k as f64, 1.0]);
        }
        let net = Network::from_positions(&pts, 1.5, 0.05).unwrap();
        let good: Vec<_> = pts.iter().map(|&p| Some(p)).collect();
        let check = SelfCheck::of(&net, &good);
        assert!(!check.bent && check.outside == 0 && check.region.is_none());
        // The last column pushed 0.5 further right: only its links stretch.
        let mut bent = good.clone();
        for z in &mut bent[18..] {
            let [x, y] = z.unwrap();
            *z = Some([x + 0.5, y]);
        }
        let check = SelfCheck::of(&net, &bent);
        assert!(check.bent && check.far > 0);
        let [lo, hi] = check.region.unwrap();
        assert_eq!(lo[0], 8.0);
        assert_eq!(hi[0], 9.5);
        let worst = check.worst.unwrap();
        assert!(worst.a >= 16 && worst.b >= 18);
    }

    /// `n` nodes and one link 0–1 of length 1 ± 0.1.
    fn one_link(n: usize) -> Network {
        let link = Edge {
            a: 0,
            b: 1,
            distance: 1.0,
        };
        Network::new(n, 0.1, &[link]).unwrap()
    }

    #[test]
    fn unplaced_ends_and_missing_links_are_skipped() {
        let net = one_link(3);
        let est = [Some([0.0, 0.0]), None, Some([5.0, 5.0])];
        let check = SelfCheck::of(&net, &est);
        assert_eq!((check.links, check.outside, check.share), (0, 0, 0.0));
        assert!(!check.bent);
    }

    #[test]
    fn a_non_finite_estimate_is_far_outside() {
        let net = one_link(2);
        let est = [Some([0.0, 0.0]), Some([f64::NAN, 0.0])];
        let check = SelfCheck::of(&net, &est);
        assert_eq!((check.outside, check.far), (1, 1));
        assert!(check.bent);
    }
}

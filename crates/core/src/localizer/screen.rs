//! Screening and scoring a reference before the certified criterion runs.
//!
//! The nominal points (the ε = 0 solutions of the measured distances) lie in
//! the exact regions. When both sides' nominal q–i distances are compatible
//! with the third constraint, neither side can be excluded, so the reference
//! is surely ambiguous and the (expensive) criterion is not asked. The rest
//! get a cheap decisiveness score: how far the excluded side's nominal
//! distance is from the constraint, over the regions' expected spread, which
//! grows with ε and with ill-conditioned bases. The screen only chooses which
//! certified checks run; it never decides a side.
//!
//! ```
//! use afala_core::localizer::screen::{Base, Screen, screen};
//! use afala_core::ThirdConstraint;
//! // o = (0, 0), p = (20, 0); i near (12, 9) and q near (8, 12).
//! let base = Base::new(20.0, 15.0, 12.041594578792296);
//! let far = screen(&base, 14.422205101855956, 16.970562748477143, ThirdConstraint::qi(21.1), 0.2);
//! assert!(matches!(far, Screen::Score(s) if s > 3.0)); // i on the other side: decisive
//! // With ε = 9, a measured q–i of 13 fits both sides (5 and 21.4).
//! let loose = screen(&base, 14.422205101855956, 16.970562748477143, ThirdConstraint::qi(13.0), 9.0);
//! assert_eq!(loose, Screen::SurelyAmbiguous);
//! ```

use crate::bilateration::local_coordinates;
use crate::network::NodeId;
use crate::{Measurement, ThirdConstraint};

/// What the screen says of one reference.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Screen {
    /// Both nominal points fit the third constraint: no side can be
    /// excluded, the criterion need not run.
    SurelyAmbiguous,
    /// Worth a check; higher scores are more likely to decide (never NaN).
    Score(f64),
}

/// The parts of a reference that depend only on the base (o, p) and i: the
/// nominal point of i in the frame o = origin, p on +x.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Base {
    op: f64,
    oi: f64,
    pi: f64,
    xi: f64,
    yi: f64,
    /// The nominal point exists (the circles around o and p meet).
    nominal: bool,
    /// Sine of the angle at i (1 for a right angle, 0 when degenerate).
    sin_i: f64,
}

impl Base {
    /// The base of measured distances d̂_op, d̂_oi, d̂_pi (`op > 0`).
    pub fn new(op: f64, oi: f64, pi: f64) -> Self {
        let (xi, yi) = local_coordinates(op, oi, pi);
        Self {
            op,
            oi,
            pi,
            xi,
            yi,
            nominal: oi * oi - xi * xi >= 0.0,
            sin_i: sine(op, yi, oi, pi),
        }
    }
}

/// Screens and scores the reference (o, p, q) of base `base` with the
/// measured d̂_oq, d̂_pq, the third constraint on q–i, and the error bound ε.
pub fn screen(base: &Base, oq: f64, pq: f64, third: ThirdConstraint, eps: f64) -> Screen {
    let Base {
        op,
        oi,
        pi,
        xi,
        yi,
        nominal: i_nominal,
        sin_i,
    } = *base;
    let (xq, yq) = local_coordinates(op, oq, pq);
    let q_nominal = oq * oq - xq * xq >= 0.0;
    let d_same = norm(xq - xi, yq - yi);
    let d_opp = norm(xq - xi, yq + yi);
    let scale = op.max(oq).max(pq).max(oi).max(pi);
    let tiny = 1e-9 * scale;
    let sin_q = sine(op, yq, oq, pq);
    let spread = eps * (2.0 + 1.0 / sin_q.max(1e-3) + 1.0 / sin_i.max(1e-3)) + 1e-12 * scale;
    let nominal = i_nominal && q_nominal;
    let score = match third {
        ThirdConstraint::Measured(m) => {
            // How far each nominal distance lies outside d_qi's band.
            let (gap_s, gap_o) = match m {
                Measurement::Reading(d) => ((d_same - d).abs() - eps, (d_opp - d).abs() - eps),
                Measurement::Interval([lo, hi]) => {
                    ((lo - d_same).max(d_same - hi), (lo - d_opp).max(d_opp - hi))
                }
            };
            if nominal && gap_s < -tiny && gap_o < -tiny {
                return Screen::SurelyAmbiguous;
            }
            gap_s.max(gap_o) / spread
        }
        ThirdConstraint::RangeLower(big_d) => {
            if nominal && d_same > big_d + tiny && d_opp > big_d + tiny {
                return Screen::SurelyAmbiguous;
            }
            (big_d - d_same.min(d_opp)) / spread
        }
    };
    Screen::Score(if score.is_nan() {
        f64::NEG_INFINITY
    } else {
        score
    })
}

/// One reference to try for the node being visited, with its measured
/// distances and score.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Candidate {
    pub score: f64,
    /// The base taken from its later-localized end (o localized after p).
    pub swapped: bool,
    pub o: NodeId,
    pub p: NodeId,
    pub q: NodeId,
    pub op: f64,
    pub oq: f64,
    pub pq: f64,
    pub oi: f64,
    pub pi: f64,
    pub third: ThirdConstraint,
}

/// Sine of the angle at the apex (x, y) of triangle o, p, apex:
/// `op · |y| / (|apex − o| · |apex − p|)`; 0 when degenerate.
fn sine(op: f64, y: f64, d_o: f64, d_p: f64) -> f64 {
    let den = d_o * d_p;
    if den > 0.0 {
        (op * y.abs() / den).min(1.0)
    } else {
        0.0
    }
}

/// Euclidean norm without `hypot`'s overflow guard (several times faster;
/// the inputs are measured distances and estimates, far from overflow, and
/// the result only ranks references).
#[inline]
pub(crate) fn norm(dx: f64, dy: f64) -> f64 {
    (dx * dx + dy * dy).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sine_of_right_and_degenerate_apex() {
        // 3-4-5 triangle: the right angle is at the apex.
        let (op, d_o, d_p) = (5.0, 3.0, 4.0);
        let base = Base::new(op, d_o, d_p);
        assert!((base.sin_i - 1.0).abs() < 1e-12);
        assert_eq!(sine(5.0, 0.0, 2.0, 3.0), 0.0);
        assert_eq!(sine(5.0, 1.0, 0.0, 3.0), 0.0);
    }

    #[test]
    fn mirror_images_within_eps_are_screened_out() {
        // q exactly on line o–p: both sides' nominal distances are equal,
        // so a measured q–i equal to them fits both: surely ambiguous.
        let base = Base::new(10.0, 6.0, 8.0);
        let (xi, yi) = local_coordinates(10.0, 6.0, 8.0);
        let q = [5.0, 0.0];
        let d = (q[0] - xi).hypot(q[1] - yi);
        assert_eq!(
            screen(&base, 5.0, 5.0, ThirdConstraint::qi(d), 0.1),
            Screen::SurelyAmbiguous
        );
        // Theorem 1 with D below both nominal distances excludes nothing.
        assert_eq!(
            screen(&base, 5.0, 5.0, ThirdConstraint::RangeLower(0.5 * d), 0.1),
            Screen::SurelyAmbiguous
        );
    }

    #[test]
    fn decisive_references_score_higher_as_eps_shrinks() {
        let base = Base::new(20.0, 15.0, 12.041594578792296);
        let third = ThirdConstraint::qi(21.1);
        let score = |eps| match screen(&base, 14.422205101855956, 16.970562748477143, third, eps) {
            Screen::Score(s) => s,
            Screen::SurelyAmbiguous => f64::NEG_INFINITY,
        };
        assert!(score(0.02) > score(0.2));
        assert!(score(0.2) > score(1.0));
    }

    #[test]
    fn nan_scores_become_minus_infinity() {
        let base = Base::new(10.0, 6.0, 8.0);
        let s = screen(&base, 5.0, 5.0, ThirdConstraint::qi(f64::NAN), 0.1);
        assert_eq!(s, Screen::Score(f64::NEG_INFINITY));
    }
}

//! [`Prior`]: the temporal prior of the tracker's estimates, a random-walk
//! Kalman step per node.
//!
//! The previous epoch's estimate of node v, in the tracker's continuous
//! frame, is within its error of the previous truth, and the truth moved at
//! most m_v since (the motion bound). So it is a prior of this epoch's
//! position with variance P_v + m_v² (P_v its variance after the previous
//! step). This epoch's estimate is a measurement of the position with
//! variance R_v = 4σ²/deg_v: σ² the fit's residual variance per reading
//! (the global solve's final cost over its degrees of freedom, ε²/3 when
//! it did not run), deg_v the readings of v that were estimation targets
//! (4σ²/deg is the 2-D position variance of deg well-spread readings). The
//! step moves v to prev + K (now − prev), K = (P + m²)/(P + m² + R).
//!
//! Estimation may move positions, never across a certified side: the
//! blended estimates are kept only when every localized node still shows
//! its certified side ([`side_holds`]); otherwise the pull toward the prior
//! is halved, up to [`HALVINGS`] times, and then dropped for the epoch.

use super::Motion;
use crate::estimate::side_holds;
use crate::localizer::Localization;
use crate::network::Network;
use crate::point::Point;

/// How many times a blend that breaks a side is halved before the epoch's
/// own estimates are kept as they are.
const HALVINGS: usize = 4;

/// Each node's position variance after the last step (`None`: no estimate).
#[derive(Debug, Clone, Default)]
pub(super) struct Prior {
    variance: Vec<Option<f64>>,
}

impl Prior {
    /// Moves `out`'s estimates toward `previous` (the last epoch's, in the
    /// same frame) by the Kalman gain of each node, keeping every
    /// certified side, and records the variances.
    pub(super) fn step(
        &mut self,
        net: &Network,
        out: &mut Localization,
        previous: &[Option<Point>],
        motion: &Motion,
        eps: f64,
    ) {
        let n = out.estimates.len();
        self.variance.resize(n, None);
        let sigma2 = residual_variance(out).unwrap_or(eps * eps / 3.0);
        // Per node: this epoch's variance R and the prior's P + m² (∞: no
        // prior, the gain is 1).
        let mut r = vec![0.0; n];
        let mut prior = vec![f64::INFINITY; n];
        for v in 0..n {
            if out.estimates[v].is_none() {
                continue;
            }
            let targets = match net.neighbor_weights(v) {
                Some(w) => w.iter().filter(|&&w| w > 0.0).count(),
                None => net.degree(v),
            };
            r[v] = 4.0 * sigma2 / targets.max(1) as f64;
            if let (Some(_), Some(p)) = (previous.get(v).copied().flatten(), self.variance[v]) {
                prior[v] = p + motion.of(v).powi(2);
            }
        }
        // The gain toward this epoch's estimate, with the prior's pull
        // scaled by `pull`.
        let gain = |v: usize, pull: f64| {
            let k = if prior[v].is_finite() && r[v] > 0.0 {
                prior[v] / (prior[v] + r[v])
            } else {
                1.0
            };
            1.0 - pull * (1.0 - k)
        };
        let mut pull = 1.0;
        for _ in 0..=HALVINGS {
            let blended: Vec<Option<Point>> = (0..n)
                .map(|v| {
                    let now = out.estimates[v]?;
                    let Some(before) = previous.get(v).copied().flatten() else {
                        return Some(now);
                    };
                    let k = gain(v, pull);
                    Some([
                        before[0] + k * (now[0] - before[0]),
                        before[1] + k * (now[1] - before[1]),
                    ])
                })
                .collect();
            if (0..n).all(|v| side_holds(&blended, v, out.provenance(v))) {
                out.estimates = blended;
                break;
            }
            pull *= 0.5;
            if pull < 0.5f64.powi(HALVINGS as i32) {
                pull = 0.0; // this epoch's estimates stand alone
                break;
            }
        }
        // The variance of a blend with gain k: (1 − k)² P + k² R.
        self.variance = (0..n)
            .map(|v| {
                out.estimates[v]?;
                let k = gain(v, pull);
                let p = if prior[v].is_finite() { prior[v] } else { 0.0 };
                Some((1.0 - k).powi(2) * p + k * k * r[v])
            })
            .collect();
    }
}

/// The global solve's residual variance per reading: its final cost over
/// its links less the 2m − 3 degrees of freedom of m nodes (`None` when it
/// did not run or fitted exactly).
fn residual_variance(out: &Localization) -> Option<f64> {
    let g = out.global.as_ref()?;
    let dof = g
        .links
        .saturating_sub((2 * g.nodes).saturating_sub(3))
        .max(1);
    let s = g.final_cost / dof as f64;
    (s.is_finite() && s > 0.0).then_some(s)
}

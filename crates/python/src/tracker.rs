//! `afala.Tracker`: a moving swarm localized epoch after epoch by the
//! library's [`afala_estimate::Tracker`], each epoch on the certified
//! intervals carried from the earlier ones (docs/tracking.md); each update
//! returns what `afala.localize` returns, the report `afala track` writes
//! for that epoch (without its `"epoch"`).

use pyo3::prelude::*;

use afala_core::methods::{InitialTriangle, TriangleChoice};
use afala_core::network::Network;
use afala_core::report::{ReportSettings, TriangleRule};
use afala_core::tracker::Motion;

use crate::arrays::floats;
use crate::errors::value_error;
use crate::localize::{Arrays, Localization, error_bound, initial_triangle};
use crate::options::SettingsKwargs;

/// A tracker of a moving swarm: `Tracker(n, eps)` (or `e_max` and
/// `d_max`), then `update(edges, distances, motion=m)` once per epoch.
///
/// Every pair ever measured keeps an interval that holds its true distance,
/// carried from epoch to epoch with the motion bounds and cut by each new
/// reading, so a link lost in one epoch still serves that epoch's
/// decisions; every side is decided again on those intervals, so the
/// promise of `afala.localize` holds at every epoch. The estimates stay in
/// one frame across epochs.
///
/// `n`, `eps` (or `e_max` and `d_max`), `ranges` and `absent` ("unknown":
/// a pair missing from an epoch may be in range, the reading to use when
/// links drop) are the network-level fields of `afala track`'s first line;
/// `triangle`, `seed`, `range`, `refine`, `joint`, `patch`,
/// `initial_triangles` and `faults` are `afala.localize`'s (the triangle
/// rule applies in every epoch; by default the special rule, then any
/// triangle where it finds none). Raises ValueError for a bad bound, node
/// count or setting.
///
/// `update(edges, distances, motion=None, *, motions=None, bounds=None,
/// epoch=None)`: `edges` an m × 2 array of node ids and `distances` the m
/// readings of this epoch (each within ±eps, or within its row of
/// `bounds`, an m × 2 array of intervals); `motion` every node's
/// displacement bound since the previous epoch, or `motions` one per node
/// (needed from the second epoch on); `epoch` the epoch's number
/// (increasing, gaps allowed; default the next). Returns a
/// `Localization`. Raises ValueError naming the pair and epochs when a
/// reading contradicts the carried interval, for an unknown node, a bad
/// motion bound or an epoch out of order (nothing is fused then), or when
/// the epoch has no initial triangle.
///
/// >>> import afala, numpy as np
/// >>> pts = np.array([[0, 0], [20, 0], [9, 16], [11, -9], [25, 12]], float)
/// >>> pairs = np.array([(a, b) for a in range(5) for b in range(a + 1, 5)])
/// >>> dist = lambda p: np.hypot(*(p[pairs[:, 0]] - p[pairs[:, 1]]).T)
/// >>> tracker = afala.Tracker(5, eps=0.05)
/// >>> first = tracker.update(pairs, dist(pts))
/// >>> pts[4] += [0.1, 0.0]  # node 4 moves by 0.1
/// >>> second = tracker.update(pairs[1:], dist(pts)[1:], motion=0.1)  # 0–1 lost, carried
/// >>> second.localized, tracker.epochs
/// (5, 2)
/// >>> bool(np.hypot(*(second.estimates[1] - first.estimates[1])) < 0.5)  # one frame
/// True
#[pyclass(module = "afala")]
pub struct Tracker {
    tracker: afala_estimate::Tracker,
    nodes: usize,
    eps: f64,
    settings: ReportSettings,
}

#[pymethods]
impl Tracker {
    #[new]
    #[pyo3(signature = (n, eps=None, *, e_max=None, d_max=None, ranges=None, absent=None,
                        triangle=None, seed=0, range=None, refine=None, joint=None, patch=true,
                        initial_triangles=None, faults=None))]
    #[allow(clippy::too_many_arguments)] // mirrors the Python keyword arguments
    fn new(
        n: usize,
        eps: Option<f64>,
        e_max: Option<f64>,
        d_max: Option<f64>,
        ranges: Option<&Bound<'_, PyAny>>,
        absent: Option<&str>,
        triangle: Option<&Bound<'_, PyAny>>,
        seed: u64,
        range: Option<f64>,
        refine: Option<&Bound<'_, PyAny>>,
        joint: Option<&Bound<'_, PyAny>>,
        patch: bool,
        initial_triangles: Option<usize>,
        faults: Option<i64>,
    ) -> PyResult<Self> {
        let bound = error_bound(eps, e_max, d_max)?;
        Network::with_bound(n, bound, &[]).map_err(value_error)?;
        let afala = SettingsKwargs {
            refine,
            joint,
            patch,
            initial_triangles,
            faults,
        }
        .parse()?;
        let (initial, rule) = match triangle.filter(|t| !t.is_none()) {
            Some(t) => {
                let (initial, rule) = initial_triangle(t, seed, range)?;
                (Some(initial), rule)
            }
            None => (None, TriangleRule::Special),
        };
        let mut tracker =
            afala_estimate::tracker(n, bound.eps(), afala.into()).map_err(value_error)?;
        if let Some(initial) = initial {
            tracker = tracker.with_initial(initial);
        } else if range.is_some() {
            // A range without a rule: the special rule with that range.
            tracker = tracker.with_initial(InitialTriangle::Choose {
                choice: TriangleChoice::Special,
                seed,
                range,
            });
        }
        if let Some(r) = ranges.filter(|r| !r.is_none()) {
            let r = floats(r, "ranges")?;
            tracker = tracker.with_ranges(r).map_err(value_error)?;
        }
        if let Some(reading) = absent {
            tracker = tracker.with_absent(reading.parse().map_err(value_error)?);
        }
        let settings = ReportSettings {
            input: "<tracker>".to_string(),
            triangle: rule,
            range,
            seed,
            refine: afala.refine,
        };
        Ok(Self {
            tracker,
            nodes: n,
            eps: bound.eps(),
            settings,
        })
    }

    /// One epoch (see the class docs).
    #[pyo3(signature = (edges, distances, motion=None, *, motions=None, bounds=None, epoch=None))]
    #[allow(clippy::too_many_arguments)] // mirrors the Python keyword arguments
    fn update(
        &mut self,
        py: Python<'_>,
        edges: &Bound<'_, PyAny>,
        distances: &Bound<'_, PyAny>,
        motion: Option<f64>,
        motions: Option<&Bound<'_, PyAny>>,
        bounds: Option<&Bound<'_, PyAny>>,
        epoch: Option<u64>,
    ) -> PyResult<Localization> {
        let spec = Arrays {
            n: self.nodes,
            edges,
            distances,
            eps: Some(self.eps),
            e_max: None,
            d_max: None,
            bounds: bounds.filter(|b| !b.is_none()),
            ranges: None,
        }
        .spec()?;
        let motions = motions.filter(|m| !m.is_none());
        let motion = match (motion, motions) {
            (Some(_), Some(_)) => return Err(value_error("give motion or motions, not both")),
            (Some(m), None) => Motion::Global(m),
            (None, Some(ms)) => Motion::PerNode(floats(ms, "motions")?),
            (None, None) if self.tracker.epochs() == 0 => Motion::Global(0.0),
            (None, None) => {
                return Err(value_error(
                    "no motion (or motions): every epoch after the first needs the \
                     displacement bound since the previous one",
                ));
            }
        };
        let epoch = epoch.unwrap_or_else(|| self.tracker.fusion().next_epoch());
        let (tracker, settings) = (&mut self.tracker, &self.settings);
        py.detach(|| {
            let result = tracker
                .update_epoch(epoch, &spec.edges, &motion)
                .map_err(|e| e.to_string())?;
            let net = tracker.network().ok_or("no network")?;
            Ok::<_, String>(Localization::new(settings, net, &result))
        })
        .map_err(value_error)
    }

    /// The number of epochs fused so far.
    #[getter]
    fn epochs(&self) -> u64 {
        self.tracker.epochs()
    }

    /// The number of nodes.
    #[getter]
    fn nodes(&self) -> usize {
        self.nodes
    }

    /// The fused interval [lo, hi] of the pair (a, b), None for a pair never
    /// measured.
    fn interval(&self, a: usize, b: usize) -> Option<(f64, f64)> {
        self.tracker
            .fusion()
            .interval(a, b)
            .map(|[lo, hi]| (lo, hi))
    }

    fn __repr__(&self) -> String {
        format!(
            "<afala.Tracker: {} nodes, {} epochs>",
            self.nodes,
            self.tracker.epochs()
        )
    }
}

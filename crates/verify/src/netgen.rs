//! Bounded-error networks with their truth.
//!
//! Nodes are placed in a square whose side gives the requested mean degree;
//! optional layouts put some nodes (nearly) on the line through two others
//! and some at (or a hair inside/outside) the edge of another node's range.
//! Links follow the model of docs/design.md §2 exactly: i, j are neighbours iff
//! `d_ij ≤ min(r_i, r_j)` for the (f64) true distance d_ij. Every measured
//! distance is `|d + e|` with `|e| ≤ ε`, drawn by an [`ErrorModel`]; pinned
//! errors are exactly ±ε. With motion the network is told
//! `ε = e_max + d_max` (Lemmas 1–2). With [`Heights::Spread`] the nodes
//! fly at different heights: links and readings are 3-D, the network is told
//! each node's barometer altitude and bound, and the truth it must keep is
//! the horizontal layout.

use afala_core::altitude::Altitude;
use afala_core::methods::Point;
use afala_core::network::{
    Edge, EdgeBound, EdgeSpec, ErrorBound, Network, NetworkError, NetworkSpec, NodeId,
};
use afala_core::point::dist;
use rand::{Rng, RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// How errors are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum ErrorModel {
    /// Uniform in [−ε, ε].
    Uniform,
    /// Exactly +ε or −ε.
    Pinned,
    /// N(0, ε²) clipped to ±ε (the paper's δ = ε).
    ClippedNormal,
    /// Half of the edges pinned at ±ε, the rest uniform.
    Mixed,
    /// Measurement error N(0, δ²) clipped to ±δ plus a motion perturbation
    /// uniform in [−d_max, d_max]; ε = δ + d_max, `delta_share = δ / ε`.
    Motion {
        /// δ / ε.
        delta_share: f64,
        /// Pin both parts at their bounds.
        pinned: bool,
    },
    /// Each edge with its own bound: the ±ε network re-measured
    /// by [`TrueNetwork::with_edge_bounds`], asymmetric bounds up to 2ε on
    /// either side and a fraction `nlos` of links reading long by up to 2ε.
    EdgeBounds {
        /// Fraction of NLOS links.
        nlos: f64,
    },
    /// The affine law `|e| ≤ a + b·d` with `a = a_share·ε`, plus a fraction
    /// `nlos` of links reading long by up to 2ε, told to the network as its
    /// `"error_model"` (so every edge is the interval the model derives).
    Affine {
        /// a / ε.
        a_share: f64,
        /// The proportional part b (< 1).
        b: f64,
        /// Fraction of NLOS links.
        nlos: f64,
        /// Pin the LOS error at ±(a + b·d) and the bias at 0 or 2ε.
        pinned: bool,
    },
}

/// The nodes' heights (2.5-D: distances are 3-D readings).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Heights {
    /// All in one plane: readings are horizontal distances.
    Planar,
    /// True heights uniform in [0, spread], read by a barometer within
    /// ±eps (pinned at ±eps half the time); links and readings are 3-D and
    /// the network is told the altitudes.
    Spread {
        /// Height range.
        spread: f64,
        /// Barometer bound.
        eps: f64,
    },
}

/// Parameters of one network case.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct NetParams {
    /// Number of nodes.
    pub nodes: usize,
    /// Communication range (the largest, with per-node ranges).
    pub radius: f64,
    /// Per-node ranges drawn in [0.7 r, r].
    pub per_node_ranges: bool,
    /// Target mean degree (sets the square's side).
    pub degree: f64,
    /// The error bound ε.
    pub eps: f64,
    /// The error model.
    pub errors: ErrorModel,
    /// Nodes moved (nearly) onto the line through two others.
    pub collinear: usize,
    /// Nodes moved to the edge of another node's range.
    pub edge_of_range: usize,
    /// Heights of the nodes.
    pub heights: Heights,
    /// Seed of every random draw.
    pub seed: u64,
}

/// A network with the truth it was measured from.
#[derive(Debug, Clone)]
pub struct TrueNetwork {
    /// The parameters.
    pub params: NetParams,
    /// True positions.
    pub positions: Vec<Point>,
    /// Communication ranges.
    pub ranges: Vec<f64>,
    /// True heights, with [`Heights::Spread`].
    pub heights: Option<Vec<f64>>,
    /// The altitudes the network is told (barometer readings and bounds).
    pub altitudes: Option<Vec<Altitude>>,
    /// The measured network.
    pub network: Network,
    /// Largest |d̂ − d| over the edges as first drawn (≤ ε for the ±ε
    /// models; [`ErrorModel::Affine`] and [`ErrorModel::EdgeBounds`] are
    /// checked against their own intervals by
    /// [`TrueNetwork::outside_bounds`]).
    pub max_error: f64,
}

impl TrueNetwork {
    /// The true distance a link measures: horizontal, or 3-D with heights.
    pub fn true_distance(&self, a: NodeId, b: NodeId) -> f64 {
        let d = dist(self.positions[a], self.positions[b]);
        match &self.heights {
            Some(h) => d.hypot(h[a] - h[b]),
            None => d,
        }
    }

    /// The edges whose stated interval misses the true distance by more
    /// than `slack` (the generator's own check: empty for every model).
    pub fn outside_bounds(&self, slack: f64) -> Vec<(NodeId, NodeId, f64, [f64; 2])> {
        let net = &self.network;
        net.edges()
            .filter_map(|e| {
                let d = dist(self.positions[e.a], self.positions[e.b]);
                // An edge without a usable band counts as outside.
                let band = net
                    .measurement(e.a, e.b)
                    .and_then(|m| m.band(Some(net.eps())).ok());
                let (lo, hi) = band.map_or((f64::NAN, f64::NAN), |b| (b.inner(), b.outer()));
                let inside = d >= lo - slack && d <= hi + slack;
                (!inside).then_some((e.a, e.b, d, [lo, hi]))
            })
            .collect()
    }

    /// The same links re-measured with per-edge bounds (seeded): each edge
    /// gets its own asymmetric bound `[d̂ − below, d̂ + above]` with
    /// `below, above ∈ [0, 2ε]` and a reading that keeps the truth inside
    /// (ends included, a quarter of them pinned at an end); a fraction
    /// `nlos` of the edges reads long by up to `b_nlos` and is told so
    /// (`below = ε + b_nlos`, `above = ε`). Edges keep the network's ε
    /// with probability 1/4 (then the reading is within ±ε as before).
    ///
    /// # Errors
    /// [`NetworkError`] only for invalid parameters.
    pub fn with_edge_bounds(
        &self,
        seed: u64,
        nlos: f64,
        b_nlos: f64,
    ) -> Result<Network, NetworkError> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let eps = self.params.eps;
        let mut edges = Vec::new();
        for e in self.network.edges() {
            let d = self.true_distance(e.a, e.b);
            let pick = |rng: &mut ChaCha8Rng, lo: f64, hi: f64| match rng.random_range(0..8) {
                0 => lo,
                1 => hi,
                _ => rng.random_range(lo..=hi),
            };
            let spec = if rng.random_bool(nlos.clamp(0.0, 1.0)) {
                // Long by up to b_nlos, plus an error within ±ε.
                let reading =
                    (d + pick(&mut rng, 0.0, b_nlos) + pick(&mut rng, -eps, eps)).max(0.0);
                EdgeSpec::with_bound(
                    Edge {
                        a: e.a,
                        b: e.b,
                        distance: reading,
                    },
                    EdgeBound::Skewed {
                        below: eps + b_nlos,
                        above: eps,
                    },
                )
            } else if rng.random_bool(0.25) {
                EdgeSpec::from(Edge {
                    a: e.a,
                    b: e.b,
                    distance: (d + pick(&mut rng, -eps, eps)).max(0.0),
                })
            } else {
                let (below, above) = (
                    rng.random_range(0.0..=2.0 * eps),
                    rng.random_range(0.0..=2.0 * eps),
                );
                // truth ∈ [d̂ − below, d̂ + above] ⇔ d̂ ∈ [d − above, d + below].
                let reading = pick(&mut rng, (d - above).max(0.0), d + below);
                EdgeSpec::with_bound(
                    Edge {
                        a: e.a,
                        b: e.b,
                        distance: reading,
                    },
                    EdgeBound::Skewed { below, above },
                )
            };
            edges.push(spec);
        }
        Network::from_spec(&NetworkSpec {
            nodes: self.network.len(),
            bound: self.params.bound(),
            edges,
            ranges: None,
            error_model: None,
            altitudes: self.altitudes.clone(),
            absent: Default::default(),
            out_of_range: Vec::new(),
        })
    }
}

fn normal(rng: &mut impl Rng) -> f64 {
    let u1: f64 = rng.random_range(f64::MIN_POSITIVE..1.0);
    let u2: f64 = rng.random_range(0.0..1.0);
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

fn sign(rng: &mut impl Rng) -> f64 {
    if rng.random_bool(0.5) { 1.0 } else { -1.0 }
}

impl NetParams {
    /// The bound the network is told, as an [`ErrorBound`].
    pub fn bound(&self) -> ErrorBound {
        match self.errors {
            ErrorModel::Motion { delta_share, .. } => {
                let e_max = self.eps * delta_share.clamp(0.0, 1.0);
                ErrorBound::Motion {
                    e_max,
                    d_max: self.eps - e_max,
                }
            }
            _ => ErrorBound::Eps { eps: self.eps },
        }
    }

    /// The error model the network is told, for [`ErrorModel::Affine`].
    pub fn told_model(&self) -> Option<afala_core::error_model::ErrorModel> {
        use afala_core::error_model::{ErrorLaw, ErrorModel as Told};
        match self.errors {
            ErrorModel::Affine { a_share, b, .. } => Some(Told {
                law: ErrorLaw::Affine {
                    a: a_share.clamp(0.0, 1.0) * self.eps,
                    b: b.clamp(0.0, 0.5),
                },
                nlos: 2.0 * self.eps,
            }),
            _ => None,
        }
    }

    /// A reading of the true distance `d` under the affine model.
    fn affine_reading(&self, d: f64, rng: &mut impl Rng) -> f64 {
        let ErrorModel::Affine { nlos, pinned, .. } = self.errors else {
            unreachable!("affine only")
        };
        let Some(told) = self.told_model() else {
            unreachable!("affine only")
        };
        let afala_core::error_model::ErrorLaw::Affine { a, b } = told.law else {
            unreachable!("affine law")
        };
        let bound = a + b * d;
        let e = if pinned {
            sign(rng) * bound
        } else {
            rng.random_range(-1.0..=1.0) * bound
        };
        let bias = if rng.random_bool(nlos.clamp(0.0, 1.0)) {
            if pinned {
                told.nlos
            } else {
                rng.random_range(0.0..=told.nlos)
            }
        } else {
            0.0
        };
        (d + e + bias).max(0.0)
    }

    /// `nodes` uniform in a `side` × `side` square with one range `radius`
    /// and no special layouts (the paper's setting).
    ///
    /// ```
    /// use afala_verify::netgen::{ErrorModel, NetParams};
    /// let p = NetParams::in_square(100, 100.0, 30.0, 0.2, ErrorModel::Uniform, 1);
    /// assert!((p.side() - 100.0).abs() < 1e-9);
    /// let net = p.generate()?;
    /// assert_eq!(net.positions.len(), 100);
    /// assert!(net.max_error <= 0.2);
    /// # Ok::<(), afala_core::network::NetworkError>(())
    /// ```
    pub fn in_square(
        nodes: usize,
        side: f64,
        radius: f64,
        eps: f64,
        errors: ErrorModel,
        seed: u64,
    ) -> Self {
        let n = nodes.max(2) as f64;
        Self {
            nodes,
            radius,
            per_node_ranges: false,
            degree: n * std::f64::consts::PI * (radius / side).powi(2),
            eps,
            errors,
            collinear: 0,
            edge_of_range: 0,
            heights: Heights::Planar,
            seed,
        }
    }

    /// The side of the square for the target degree.
    pub fn side(&self) -> f64 {
        let n = self.nodes.max(2) as f64;
        self.radius * (n * std::f64::consts::PI / self.degree.max(1.0)).sqrt()
    }

    fn error(&self, rng: &mut impl Rng) -> f64 {
        let eps = self.eps;
        match self.errors {
            ErrorModel::Uniform => rng.random_range(-1.0..=1.0) * eps,
            ErrorModel::Pinned => sign(rng) * eps,
            ErrorModel::ClippedNormal => (eps * normal(rng)).clamp(-eps, eps),
            ErrorModel::Mixed => {
                if rng.random_bool(0.5) {
                    sign(rng) * eps
                } else {
                    rng.random_range(-1.0..=1.0) * eps
                }
            }
            // Drawn per edge by `affine_reading`; re-drawn by
            // `with_edge_bounds` (±ε first).
            ErrorModel::Affine { .. } | ErrorModel::EdgeBounds { .. } => {
                rng.random_range(-1.0..=1.0) * eps
            }
            ErrorModel::Motion { pinned, .. } => {
                let ErrorBound::Motion { e_max, d_max } = self.bound() else {
                    unreachable!()
                };
                if pinned {
                    sign(rng) * e_max + sign(rng) * d_max
                } else {
                    let m = if d_max > 0.0 {
                        rng.random_range(-d_max..=d_max)
                    } else {
                        0.0
                    };
                    (e_max * normal(rng)).clamp(-e_max, e_max) + m
                }
            }
        }
    }

    /// Generates the network.
    ///
    /// # Errors
    /// [`NetworkError`] only for invalid parameters (ε < 0 and the like).
    pub fn generate(&self) -> Result<TrueNetwork, NetworkError> {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let n = self.nodes.max(1);
        let side = self.side();
        let r = self.radius;
        let mut pos: Vec<Point> = (0..n)
            .map(|_| [rng.random_range(0.0..side), rng.random_range(0.0..side)])
            .collect();
        let ranges: Vec<f64> = (0..n)
            .map(|_| {
                if self.per_node_ranges {
                    rng.random_range(0.7 * r..=r)
                } else {
                    r
                }
            })
            .collect();
        if n >= 3 {
            for _ in 0..self.collinear {
                let k = rng.random_range(0..n);
                let a = rng.random_range(0..n);
                let b = rng.random_range(0..n);
                if a == b || a == k || b == k {
                    continue;
                }
                let (pa, pb) = (pos[a], pos[b]);
                let len = dist(pa, pb);
                if len == 0.0 {
                    continue;
                }
                let t = rng.random_range(-0.5..1.5);
                let off = [0.0, 1e-12 * r, 1e-9 * r, 0.1 * self.eps, self.eps]
                    [rng.random_range(0..5)]
                    * sign(&mut rng);
                let (ux, uy) = ((pb[0] - pa[0]) / len, (pb[1] - pa[1]) / len);
                pos[k] = [
                    pa[0] + t * (pb[0] - pa[0]) - uy * off,
                    pa[1] + t * (pb[1] - pa[1]) + ux * off,
                ];
            }
            for _ in 0..self.edge_of_range {
                let k = rng.random_range(0..n);
                let j = rng.random_range(0..n);
                if j == k {
                    continue;
                }
                let reach = ranges[j].min(ranges[k]);
                let off = [
                    0.0,
                    1e-12 * r,
                    -1e-12 * r,
                    1e-6 * r,
                    -1e-6 * r,
                    0.5 * self.eps,
                ][rng.random_range(0..6)];
                let th = rng.random_range(0.0..std::f64::consts::TAU);
                pos[k] = [
                    pos[j][0] + (reach + off) * th.cos(),
                    pos[j][1] + (reach + off) * th.sin(),
                ];
            }
        }
        // Heights from their own stream, so planar cases draw as before.
        let (heights, altitudes) = match self.heights {
            Heights::Planar => (None, None),
            Heights::Spread { spread, eps } => {
                let mut hr = ChaCha8Rng::seed_from_u64(self.seed ^ 0x0005_eed0_fa17_17de);
                let (spread, eps) = (spread.max(0.0), eps.max(0.0));
                let h: Vec<f64> = (0..n).map(|_| hr.random_range(0.0..=spread)).collect();
                let told = h
                    .iter()
                    .map(|&t| {
                        let e = if hr.random_bool(0.5) {
                            sign(&mut hr) * eps
                        } else {
                            hr.random_range(-eps..=eps)
                        };
                        Altitude { h: t + e, eps }
                    })
                    .collect();
                (Some(h), Some(told))
            }
        };
        let mut edges = Vec::new();
        let mut max_error: f64 = 0.0;
        for a in 0..n {
            for b in a + 1..n {
                let flat = dist(pos[a], pos[b]);
                let d = heights.as_ref().map_or(flat, |h| flat.hypot(h[a] - h[b]));
                if d <= ranges[a].min(ranges[b]) {
                    let m = if matches!(self.errors, ErrorModel::Affine { .. }) {
                        self.affine_reading(d, &mut rng)
                    } else {
                        (d + self.error(&mut rng)).abs()
                    };
                    max_error = max_error.max((m - d).abs());
                    edges.push(Edge { a, b, distance: m });
                }
            }
        }
        let network = match (self.told_model(), &altitudes) {
            (None, None) => Network::with_bound(n, self.bound(), &edges)?,
            (model, _) => Network::from_spec(&NetworkSpec {
                nodes: n,
                bound: self.bound(),
                edges: edges.iter().copied().map(EdgeSpec::from).collect(),
                ranges: None,
                error_model: model,
                altitudes: altitudes.clone(),
                absent: Default::default(),
                out_of_range: Vec::new(),
            })?,
        };
        let mut tn = TrueNetwork {
            params: *self,
            positions: pos,
            heights,
            altitudes,
            ranges,
            network,
            max_error,
        };
        if let ErrorModel::EdgeBounds { nlos } = self.errors {
            tn.network =
                tn.with_edge_bounds(self.seed ^ 0x9e37_79b9_7f4a_7c15, nlos, 2.0 * self.eps)?;
        }
        Ok(tn)
    }
}

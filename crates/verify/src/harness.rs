//! Fuzz harnesses, shared by the cargo-fuzz targets in `fuzz/` (which
//! depend on this crate and call them) and by `tests/fuzz_corpus.rs`
//! (which runs the committed seed corpus as ordinary tests). Each harness
//! panics on a property violation and must not panic on any input
//! otherwise.
//!
//! Depends on `afala_core`, `afala_geom` and `serde_json` only.

use afala_core::Decision;
use afala_core::altitude::Altitude;
use afala_core::check::answer_line;
use afala_core::criterion::{Criterion, Exact, Grid};
use afala_core::localizer::NodeStatus;
use afala_core::methods::{InitialTriangle, TriangleChoice};
use afala_core::network::{Edge, EdgeBound, EdgeSpec, ErrorBound, Network, NetworkSpec};
use afala_core::{LocalConfig, Measurement, ThirdConstraint};
use afala_geom::{Band, DistanceBounds, MAX_VALUE, Region, Ring, Side, SweptRing, Tolerance};

/// Above [`MAX_VALUE`] squared distances come near f64 overflow
/// (√f64::MAX ≈ 1.3e154). The constructors reject such inputs (finding 1
/// of docs/verification.md, fixed), but a region's scale (d + ε) can still
/// pass it; at that scale the harness only requires no panic and
/// `min ≤ max`.
fn assert_bounds_at(b: &DistanceBounds, what: &str, scale: f64) {
    if scale > MAX_VALUE {
        assert!(
            b.min.partial_cmp(&b.max) != Some(std::cmp::Ordering::Greater),
            "{what}: min > max: {b:?}"
        );
        return;
    }
    assert_bounds(b, what);
}

fn assert_bounds(b: &DistanceBounds, what: &str) {
    assert!(
        b.min.is_finite() && b.max.is_finite() && b.min >= 0.0 && b.min <= b.max,
        "{what}: bounds not ordered and finite: {b:?}"
    );
}

/// (i) `afala check` lines: every input gets exactly one JSON answer; a
/// successful one parses back as a response with ordered, finite bounds,
/// and asking again gives the same answer (determinism).
pub fn check_line(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    for line in text.lines().take(8) {
        for criterion in [&Exact::default() as &dyn Criterion, &Grid] {
            let a = answer_line(line, criterion);
            assert!(!a.json.contains('\n'), "answer spans lines: {}", a.json);
            let v: serde_json::Value = serde_json::from_str(&a.json).expect("answer is JSON");
            if a.ok {
                let r: Decision = serde_json::from_str(&a.json).expect("a response");
                for b in [r.same, r.opposite].into_iter().flatten() {
                    assert_bounds(&b, criterion.name());
                }
            } else {
                assert!(v.get("error").is_some_and(|e| e.is_string()), "{}", a.json);
            }
            assert_eq!(a, answer_line(line, criterion), "not deterministic");
        }
    }
}

/// Reads f64s from bytes: each value takes one tag byte; tags pick raw bit
/// patterns (NaN, ±inf, subnormals, huge), small integers, or values in
/// [0, 64) from two bytes, so that both garbage and plausible geometry are
/// reached.
pub struct Floats<'a> {
    data: &'a [u8],
}

impl<'a> Floats<'a> {
    /// Reads from `data`.
    pub fn new(data: &'a [u8]) -> Self {
        Self { data }
    }

    fn take(&mut self, n: usize) -> Option<&'a [u8]> {
        if self.data.len() < n {
            return None;
        }
        let (a, b) = self.data.split_at(n);
        self.data = b;
        Some(a)
    }

    /// The next value (0 when the input is exhausted).
    pub fn next_f64(&mut self) -> f64 {
        let Some(tag) = self.take(1) else { return 0.0 };
        match tag[0] % 8 {
            0 => self
                .take(8)
                .map(|b| f64::from_le_bytes(b.try_into().unwrap()))
                .unwrap_or(0.0),
            1 => f64::from(tag[0] >> 3),
            2 => [
                0.0,
                -0.0,
                f64::NAN,
                f64::INFINITY,
                -f64::INFINITY,
                f64::MIN_POSITIVE,
                f64::MAX,
                1e-300,
            ][usize::from(tag[0] >> 5)],
            _ => self
                .take(2)
                .map(|b| f64::from(u16::from_le_bytes([b[0], b[1]])) / 1024.0)
                .unwrap_or(1.0),
        }
    }
}

/// (ii) Region construction and bounds from arbitrary f64s: no panic;
/// whenever bounds are reported they are ordered, finite and symmetric in
/// their arguments up to rounding, and mirroring preserves them. In
/// interval mode (the first byte's `/ 3` is odd) every distance is an
/// asymmetric band `[d − |a|, d + |b|]` (a per-edge bound) and the configuration
/// spells each field as an interval.
pub fn region_bounds(data: &[u8]) {
    let (v, tolerance) = region_inputs(data);
    let intervals = data.first().is_some_and(|b| (b / 3) % 2 == 1);
    let (eps, s_lo, s_hi) = (v[0], v[1], v[1] + v[2].abs());
    // The asymmetric offsets, read after the nine values.
    let mut more = Floats::new(data);
    let off: Vec<f64> = (0..13).map(|_| more.next_f64()).skip(9).collect();
    let band = |d: f64, below: f64, above: f64| {
        if intervals {
            Band::between((d - below.abs()).max(0.0), d + above.abs())
        } else {
            Band::around(d, eps)
        }
    };
    let build = |d_o: f64, d_p: f64, side: Side| -> Option<Region> {
        let ring = Ring::with_band([0.0, 0.0], band(d_o, off[0], off[1]).ok()?).ok()?;
        let swept = if intervals {
            SweptRing::over(
                Band::between(s_lo, s_hi).ok()?,
                band(d_p, off[2], off[3]).ok()?,
            )
        } else {
            SweptRing::new(s_lo, s_hi, d_p, eps).ok()?
        };
        Region::new(&ring, &swept, side, tolerance).ok()
    };
    let a = build(v[3], v[4], Side::Upper);
    let b = build(
        v[5],
        v[6],
        if v[7] > 32.0 {
            Side::Lower
        } else {
            Side::Upper
        },
    );
    if let (Some(a), Some(b)) = (a, b) {
        let ab = DistanceBounds::between(&a, &b);
        let ba = DistanceBounds::between(&b, &a);
        assert_eq!(ab.is_some(), ba.is_some());
        if let (Some(x), Some(y)) = (ab, ba) {
            let scale = a.scale().max(b.scale());
            assert_bounds_at(&x, "a-b", scale);
            assert_bounds_at(&y, "b-a", scale);
            if scale > MAX_VALUE {
                return;
            }
            let tol = 1e-9 * scale.max(1.0);
            assert!(
                (x.max - y.max).abs() <= tol && (x.min - y.min).abs() <= tol,
                "{x:?} vs {y:?}"
            );
            let m = DistanceBounds::between(&a.mirrored(), &b.mirrored()).expect("mirrors");
            assert!(
                (x.max - m.max).abs() <= tol && (x.min - m.min).abs() <= tol,
                "{x:?} vs mirrored {m:?}"
            );
        }
    }
    // The same numbers as a local configuration.
    let third = if v[7] > 32.0 {
        ThirdConstraint::qi(v[8])
    } else {
        ThirdConstraint::RangeLower(v[8])
    };
    let cfg = if intervals {
        let iv = |d: f64, below: f64, above: f64| {
            Measurement::Interval([d - below.abs(), d + above.abs()])
        };
        let third = match third {
            ThirdConstraint::Measured(Measurement::Reading(d)) => {
                ThirdConstraint::Measured(iv(d, off[1], off[2]))
            }
            t => t,
        };
        let fields = [
            Measurement::Interval([s_lo, s_hi]),
            iv(v[3], off[0], off[1]),
            iv(v[4], off[2], off[3]),
            Measurement::Reading(v[5]),
            iv(v[6], off[3], off[0]),
        ];
        // `eps` left out when it is not a valid bound: the readings then
        // need it and the configuration is rejected, by name.
        LocalConfig::from_measurements((eps >= 0.0).then_some(eps), fields, third)
    } else {
        LocalConfig::new(eps, v[1], v[3], v[4], v[5], v[6], third)
    };
    if let Ok(cfg) = cfg {
        for criterion in [&Exact::default() as &dyn Criterion, &Grid] {
            if let Ok(d) = criterion.decide(&cfg) {
                for b in [d.same, d.opposite].into_iter().flatten() {
                    assert_bounds_at(&b, criterion.name(), cfg.scale());
                }
            }
        }
    }
}

/// (iii) Network input plus localization. The first byte picks the mode:
/// even — the rest is `NetworkSpec` JSON; odd — a small network built from
/// the bytes (node count, ε, edges with distances), which reaches the
/// localizer far more often than random JSON does; with bit 1 also set,
/// each edge reads a tag and may carry its own bound (`eps`, `below`/
/// `above` or an interval). No panic; a localized node has a
/// finite estimate and its recorded configuration matches the network.
pub fn network(data: &[u8]) {
    let Some((net, mode)) = network_input(data) else {
        return;
    };
    network_properties(&net, mode);
}

/// The network [`network`] builds from `data`, with the mode byte; `None`
/// when the input is rejected (which must not panic either).
pub fn network_input(data: &[u8]) -> Option<(Network, u8)> {
    let (&mode, rest) = data.split_first()?;
    let net = if mode % 2 == 0 {
        let text = std::str::from_utf8(rest).ok()?;
        let spec = serde_json::from_str::<NetworkSpec>(text).ok()?;
        // Huge node counts are valid (up to 2^24) but make every run slow;
        // the constructor's own limit is exercised by the JSON below it.
        if spec.nodes > 4096 {
            let _ = Network::from_spec(&spec);
            return None;
        }
        Network::from_spec(&spec).ok()?
    } else {
        let own_bounds = mode & 2 != 0;
        let mut f = Floats::new(rest);
        let nodes = (f.next_f64().abs() as usize % 24).max(1);
        let eps = f.next_f64();
        // Bit 2: UAVs at different heights, each node's altitude and bound
        // read before the edges (whose distances are then 3-D readings).
        let altitudes = (mode & 4 != 0).then(|| {
            (0..nodes)
                .map(|_| Altitude {
                    h: f.next_f64(),
                    eps: f.next_f64(),
                })
                .collect::<Vec<_>>()
        });
        let mut edges = Vec::new();
        while let Some(pair) = f.take(2) {
            let (a, b) = (usize::from(pair[0]) % nodes, usize::from(pair[1]) % nodes);
            let edge = Edge {
                a,
                b,
                distance: f.next_f64(),
            };
            let tag = if own_bounds {
                f.take(1).map_or(0, |t| t[0] % 4)
            } else {
                0
            };
            edges.push(match tag {
                1 => EdgeSpec::with_bound(edge, EdgeBound::Eps(f.next_f64())),
                2 => EdgeSpec::with_bound(
                    edge,
                    EdgeBound::Skewed {
                        below: f.next_f64(),
                        above: f.next_f64(),
                    },
                ),
                3 => {
                    let lo = f.next_f64();
                    EdgeSpec::with_bound(edge, EdgeBound::Interval([lo, lo + f.next_f64()]))
                }
                _ => EdgeSpec::from(edge),
            });
            if edges.len() > 200 {
                break;
            }
        }
        Network::from_spec(&NetworkSpec {
            nodes,
            bound: ErrorBound::Eps { eps },
            edges,
            ranges: None,
            error_model: None,
            altitudes,
            absent: Default::default(),
            out_of_range: Vec::new(),
        })
        .ok()?
    };
    Some((net, mode))
}

fn network_properties(net: &Network, mode: u8) {
    let spec = net.to_spec();
    let text = serde_json::to_string(&spec).expect("encodes");
    let back: NetworkSpec = serde_json::from_str(&text).expect("decodes");
    // Exact (finding 2 of docs/verification.md: serde_json's
    // `float_roundtrip`).
    assert_eq!(
        Network::from_spec(&back).as_ref(),
        Ok(net),
        "spec round trip"
    );
    let bb = afala_core::bi_boundary::BiBoundary::new(net);
    for initial in [
        InitialTriangle::Choose {
            choice: TriangleChoice::Random,
            seed: u64::from(mode),
            range: None,
        },
        InitialTriangle::Choose {
            choice: TriangleChoice::Special,
            seed: 1,
            range: None,
        },
        InitialTriangle::Given([0, 1, 2]),
    ] {
        let Ok(loc) = afala_estimate::localizer(Default::default()).localize_from(net, initial)
        else {
            continue;
        };
        for (i, s) in loc.status.iter().enumerate() {
            match s {
                NodeStatus::Initial | NodeStatus::Localized(_) => {
                    let e = loc.estimates[i].expect("placed nodes have estimates");
                    assert!(
                        e[0].is_finite() && e[1].is_finite(),
                        "estimate of {i}: {e:?}"
                    );
                }
                NodeStatus::Unlocalized(_) => assert!(loc.estimates[i].is_none()),
            }
            if let NodeStatus::Localized(p) = s {
                assert!(p.matches_network(net, &bb, i), "provenance of {i}");
            }
        }
    }
}

/// The nine values [`region_bounds`] reads from `data`, and the tolerance
/// it picks (for reproducing findings).
pub fn region_inputs(data: &[u8]) -> (Vec<f64>, Tolerance) {
    let mut f = Floats::new(data);
    let v: Vec<f64> = (0..9).map(|_| f.next_f64()).collect();
    // `Tolerance::sagitta` clamps τ to [ε/10⁴, ε] (findings 3 and 4 of
    // docs/verification.md, fixed), but τ well below the default still
    // costs seconds on some regions (finding 6); the harness keeps τ at
    // least the default ε/400 so the fuzzer explores rather than waits.
    let e = v[0].abs();
    let tolerance = match data.first().map(|b| b % 3) {
        Some(0) if v[8].is_finite() => Tolerance::Absolute(v[8].abs().max(e / 400.0)),
        Some(1) if v[8].is_finite() => Tolerance::RelativeToEps(v[8].abs().max(1.0 / 400.0)),
        _ => Tolerance::default(),
    };
    (v, tolerance)
}

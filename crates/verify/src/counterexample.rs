//! Counterexamples for the paper's sampled criterion ([`Grid`]).
//!
//! A counterexample is a configuration on which `Grid` declares a side
//! (`Opposite` or `Same`) while a [witness](crate::witness) — true
//! positions within ±ε of every measurement that satisfy the q–i
//! constraint — puts i strictly on the side it excluded. Placing i from
//! such a verdict flips it although every error is within ±ε.
//!
//! Two families are searched:
//! - **Theorem 1, constructed** ([`theorem1_constructed`]): the setting of
//!   docs/design.md §1's measurement. A random truth with q and i on the same
//!   side and errors within ±ε gives the five measurements; the largest
//!   same-side |q−i| consistent with them is found by search, and D_qi is
//!   set below it, so a same-side witness with |q−i| > D_qi exists by
//!   construction. `Grid` is then asked; every `Opposite` is refuted.
//! - **Random** ([`random_search`]): random truths and measurements with
//!   either theorem; whenever `Grid` decides, a witness is searched on the
//!   excluded side.

use afala_core::criterion::{Criterion, Exact, Grid};
use afala_core::{Decision, LocalConfig, ThirdConstraint, Verdict};
use afala_geom::Side;
use rand::{Rng, RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::witness::{SearchOptions, Witness, max_qi, search};

/// One refuted `Grid` verdict.
#[derive(Debug, Clone)]
pub struct Counterexample {
    /// The measured configuration.
    pub cfg: LocalConfig,
    /// Grid's decision.
    pub grid: Decision,
    /// Exact's decision on the same configuration.
    pub exact: Decision,
    /// The side of i (relative to q) that Grid excluded and the witness
    /// occupies.
    pub excluded: Side,
    /// The refuting true configuration.
    pub witness: Witness,
    /// Which search found it.
    pub family: &'static str,
}

/// Counts of one search.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Tally {
    /// Configurations generated.
    pub configs: usize,
    /// Configurations where Grid decided a side.
    pub grid_decided: usize,
    /// Grid verdicts refuted by a witness.
    pub refuted: usize,
    /// Exact verdicts refuted by a witness (must stay 0).
    pub exact_refuted: usize,
}

/// A random truth in the local frame: o, p = (op, 0), q above, i anywhere,
/// distances 5–40; returns the five true distances and |q − i|.
fn truth(rng: &mut impl Rng, same_side: Option<bool>) -> ([f64; 2], [f64; 2], f64) {
    loop {
        let op = rng.random_range(10.0..30.0);
        let q = [
            rng.random_range(-10.0..op + 10.0),
            rng.random_range(3.0..30.0),
        ];
        let mut i = [
            rng.random_range(-10.0..op + 10.0),
            rng.random_range(3.0..30.0),
        ];
        let flip = match same_side {
            Some(s) => !s,
            None => rng.random_bool(0.5),
        };
        if flip {
            i[1] = -i[1];
        }
        let d = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
        let all = [
            d(q, [0.0, 0.0]),
            d(q, [op, 0.0]),
            d(i, [0.0, 0.0]),
            d(i, [op, 0.0]),
        ];
        if all.iter().all(|&v| (5.0..=40.0).contains(&v)) {
            return (q, i, op);
        }
    }
}

fn measured(rng: &mut impl Rng, d: f64, eps: f64) -> f64 {
    let e = match rng.random_range(0..3) {
        0 => eps,
        1 => -eps,
        _ => rng.random_range(-eps..=eps),
    };
    (d + e).abs()
}

fn eps_choice(rng: &mut impl Rng) -> f64 {
    [0.2, 0.5, 1.0, 2.0][rng.random_range(0..4)]
}

fn strict(eps: f64) -> SearchOptions {
    SearchOptions {
        restarts: 32,
        seed: 1,
        min_y: 1e-3 * eps,
        interior: 1e-9,
    }
}

/// Theorem 1, constructed (see the module documentation): `configs`
/// configurations from `seed`, with D_qi set `U(0.01, gap)·ε` below the
/// largest same-side |q − i|.
pub fn theorem1_constructed(configs: usize, seed: u64, gap: f64) -> (Vec<Counterexample>, Tally) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = Vec::new();
    let mut tally = Tally::default();
    while tally.configs < configs {
        let eps = eps_choice(&mut rng);
        let (q, i, op) = truth(&mut rng, Some(true));
        let d = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
        let (o, p) = ([0.0, 0.0], [op, 0.0]);
        let Ok(base) = LocalConfig::new(
            eps,
            measured(&mut rng, op, eps),
            measured(&mut rng, d(o, q), eps),
            measured(&mut rng, d(p, q), eps),
            measured(&mut rng, d(o, i), eps),
            measured(&mut rng, d(p, i), eps),
            ThirdConstraint::RangeLower(0.0),
        ) else {
            continue;
        };
        let opts = strict(eps);
        let Some((dmax, _)) = max_qi(&base, Side::Upper, &opts) else {
            continue;
        };
        // D_qi below the largest same-side distance: a same-side truth with
        // |q − i| > D_qi exists.
        let big_d = dmax - rng.random_range(0.01..gap.max(0.011)) * eps;
        let mut cfg = base;
        cfg.third = ThirdConstraint::RangeLower(big_d);
        let Some(w) = search(&cfg, Side::Upper, &opts) else {
            continue;
        };
        tally.configs += 1;
        let (Ok(grid), Ok(exact)) = (Grid.decide(&cfg), Exact::default().decide(&cfg)) else {
            continue;
        };
        if grid.verdict.is_decided() {
            tally.grid_decided += 1;
        }
        if exact.verdict == Verdict::Opposite {
            tally.exact_refuted += 1;
        }
        if grid.verdict == Verdict::Opposite {
            tally.refuted += 1;
            out.push(Counterexample {
                cfg,
                grid,
                exact,
                excluded: Side::Upper,
                witness: w,
                family: "theorem 1, constructed",
            });
        }
    }
    (out, tally)
}

/// Random configurations with either theorem: whenever Grid decides, a
/// witness is searched on the side it excluded (and the same for Exact).
pub fn random_search(configs: usize, seed: u64) -> (Vec<Counterexample>, Tally) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = Vec::new();
    let mut tally = Tally::default();
    while tally.configs < configs {
        let eps = eps_choice(&mut rng);
        let (q, i, op) = truth(&mut rng, None);
        let d = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
        let (o, p) = ([0.0, 0.0], [op, 0.0]);
        let third = if rng.random_bool(0.5) {
            ThirdConstraint::qi(measured(&mut rng, d(q, i), eps))
        } else {
            // A lower bound a little under the truth (as a valid D_qi is).
            ThirdConstraint::RangeLower(d(q, i) - rng.random_range(0.0..3.0) * eps)
        };
        let Ok(cfg) = LocalConfig::new(
            eps,
            measured(&mut rng, op, eps),
            measured(&mut rng, d(o, q), eps),
            measured(&mut rng, d(p, q), eps),
            measured(&mut rng, d(o, i), eps),
            measured(&mut rng, d(p, i), eps),
            third,
        ) else {
            continue;
        };
        tally.configs += 1;
        let (Ok(grid), Ok(exact)) = (Grid.decide(&cfg), Exact::default().decide(&cfg)) else {
            continue;
        };
        let excluded = |v: Verdict| match v {
            Verdict::Opposite => Some(Side::Upper),
            Verdict::Same => Some(Side::Lower),
            _ => None,
        };
        if let Some(side) = excluded(exact.verdict) {
            let closed = SearchOptions {
                min_y: 0.0,
                ..strict(eps)
            };
            if search(&cfg, side, &closed).is_some() {
                tally.exact_refuted += 1;
            }
        }
        if let Some(side) = excluded(grid.verdict) {
            tally.grid_decided += 1;
            if let Some(w) = search(&cfg, side, &strict(eps)) {
                tally.refuted += 1;
                out.push(Counterexample {
                    cfg,
                    grid,
                    exact,
                    excluded: side,
                    witness: w,
                    family: "random",
                });
            }
        }
    }
    (out, tally)
}

fn bounds(b: Option<afala_geom::DistanceBounds>) -> String {
    match b {
        Some(b) => format!("[{:.4}, {:.4}]", b.min, b.max),
        None => "empty".into(),
    }
}

impl Counterexample {
    /// A Markdown section describing the case, its verdicts and the
    /// witness with every distance and its deviation in units of ε.
    pub fn markdown(&self, index: usize) -> String {
        let c = &self.cfg;
        let (theorem, third) = match c.third {
            ThirdConstraint::Measured(v) => ("Theorem 2", format!("d̂_qi = {v}")),
            ThirdConstraint::RangeLower(v) => ("Theorem 1", format!("D_qi = {v}")),
        };
        let side = match self.excluded {
            Side::Upper => "same side as q",
            Side::Lower => "opposite side from q",
        };
        let mut s = format!(
            "### {index}. {theorem} ({}): Grid says `{}`, i is on the {side}\n\n",
            self.family,
            self.grid.verdict.as_str()
        );
        s += &format!(
            "Measured: ε = {}, d̂_op = {}, d̂_oq = {}, d̂_pq = {}, d̂_oi = {}, d̂_pi = {}, {third}.\n\n",
            eps_text(c),
            c.op,
            c.oq,
            c.pq,
            c.oi,
            c.pi
        );
        s += &format!("`afala check` line: `{}`\n\n", check_line(c));
        s += &format!(
            "- Grid: `{}`, sampled same {}, opposite {}\n- Exact: `{}`, certified same {}, opposite {}\n\n",
            self.grid.verdict.as_str(),
            bounds(self.grid.same),
            bounds(self.grid.opposite),
            self.exact.verdict.as_str(),
            bounds(self.exact.same),
            bounds(self.exact.opposite)
        );
        let w = &self.witness;
        s += &format!(
            "Witness: o = ({}, {}), p = ({}, {}), q = ({}, {}), i = ({}, {}).\n\n",
            w.o[0], w.o[1], w.p[0], w.p[1], w.q[0], w.q[1], w.i[0], w.i[1]
        );
        s += "| pair | measured | witness (true) | deviation / ε |\n|---|---|---|---|\n";
        for (name, m, t, dev) in w.deviations(c) {
            let shown = match (name, c.third) {
                ("qi", ThirdConstraint::RangeLower(_)) => {
                    format!("| qi | D_qi = {m:.6} | {t:.6} | > D_qi by {:.4} ε |\n", dev)
                }
                _ => format!("| {name} | {m:.6} | {t:.6} | {dev:+.4} |\n"),
            };
            s += &shown;
        }
        s.push('\n');
        s
    }
}

/// ε as shown (`none` when every distance is an interval).
fn eps_text(c: &LocalConfig) -> String {
    c.eps.map_or_else(|| "none".to_string(), |e| e.to_string())
}

/// The configuration as an `afala check` input line.
pub fn check_line(c: &LocalConfig) -> String {
    let third = match c.third {
        ThirdConstraint::Measured(v) => format!("\"qi\":{v}"),
        ThirdConstraint::RangeLower(v) => format!("\"range_lower\":{v}"),
    };
    let eps = c.eps.map_or_else(String::new, |e| format!("\"eps\":{e},"));
    format!(
        "{{{eps}\"op\":{},\"oq\":{},\"pq\":{},\"oi\":{},\"pi\":{},{third}}}",
        c.op, c.oq, c.pq, c.oi, c.pi
    )
}

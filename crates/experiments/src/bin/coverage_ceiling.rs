//! An upper bound on what *any* sound method could localize in the Fig. 6
//! networks, by searching flip witnesses over the whole network.
//!
//! A node is localized from a base (o, p) of two placed neighbours and a
//! certified side. No method can certify i's side of o–p from the
//! measurements if some configuration X satisfies every one of them
//! (each linked pair's true distance within its interval, each unlinked
//! pair at least the bi-boundary D of Theorem 1 apart) and has i on the
//! other side of o–p *relative to a placed node q* than the truth: the
//! measurements are the same in X as in the truth, so whichever side of q
//! a method names is wrong in one of the two. Such an X is a *witness*
//! for (i, o, p, q). A base is decidable unless every placed q has one.
//!
//! The ceiling is the closure of the kept run's initial triangle under
//! "i has a decidable base (o, p) of placed neighbours". It is an upper
//! bound: a witness is only counted after it is re-checked from its
//! positions alone, and a failed search counts the base as decidable. Nodes `afala` localized are taken as decidable
//! without a search (unless `AFALA_CHECK=1`, which searches their recorded
//! reference too: a witness there would break the promise).
//!
//! The search: Levenberg–Marquardt on the squared violations (hinges on
//! each interval and on D, and on the flipped side with a margin of
//! 10⁻³ ε), from the truth with i reflected across o–p, with the half-plane
//! of i reflected, and with its complement reflected; first moving the
//! nodes within three hops of i (the rest stay at the truth), then all.
//!
//! `AFALA_CLASSIFY=1` sorts the first wave (nodes ambiguous for `afala`
//! with two placed neighbours, decidable for the ceiling on a base of
//! afala's nodes) by what decides them: the links among afala's nodes
//! and i alone, with the absent links among them, or only with the other
//! nodes' measurements; it lists each on stderr, with the absent links
//! that refute i's mirror image. Results: docs/coverage.md, "What a sound
//! method could reach".
//!
//! ```text
//! cargo run --release -p afala-experiments --bin coverage_ceiling -- RADIUS DELTA [INSTANCES] [SWEEP_SEED]
//! ```

use std::collections::HashMap;

use afala_core::bi_boundary::{BiBoundary, range_lower};
use afala_core::criterion::{Criterion, Exact};
use afala_core::methods::{Point, TriangleChoice};
use afala_core::network::Network;
use afala_core::point::{dist, orient, reflect};
use afala_core::provenance::Provenance;
use afala_sim::instance::Instance;
use afala_sim::seed::instance_seed;
use afala_sim::sweep::{Figure, SweepSpec};
use nalgebra::{DMatrix, DVector};
use rayon::prelude::*;

/// What the measurements say about every pair.
struct Constraints {
    /// Linked pairs with the interval of their true distance.
    links: Vec<(usize, usize, f64, f64)>,
    /// Unlinked pairs with the lower bound of their true distance.
    absent: Vec<(usize, usize, f64)>,
    /// Per node, the indices into `links` and `absent` it takes part in.
    link_of: Vec<Vec<usize>>,
    absent_of: Vec<Vec<usize>>,
}

impl Constraints {
    fn of(net: &Network) -> Self {
        Self::among(net, &vec![true; net.len()], true)
    }

    /// The constraints between the nodes `keep` holds only, with or without
    /// the absent links.
    fn among(net: &Network, keep: &[bool], with_absent: bool) -> Self {
        let n = net.len();
        let lower: Vec<Option<f64>> = (0..n).map(|v| net.max_neighbor_lower(v)).collect();
        let (mut links, mut absent) = (Vec::new(), Vec::new());
        let (mut link_of, mut absent_of) = (vec![Vec::new(); n], vec![Vec::new(); n]);
        for a in 0..n {
            for b in a + 1..n {
                if !(keep[a] && keep[b]) {
                    continue;
                }
                if let Some(m) = net.measurement(a, b) {
                    let band = m.band(Some(net.eps())).expect("a valid network");
                    link_of[a].push(links.len());
                    link_of[b].push(links.len());
                    links.push((a, b, band.inner(), band.outer()));
                } else if !with_absent {
                } else if let Some(d) =
                    range_lower((net.range(a), net.range(b)), (lower[a], lower[b]))
                {
                    absent_of[a].push(absent.len());
                    absent_of[b].push(absent.len());
                    absent.push((a, b, d));
                }
            }
        }
        Self {
            links,
            absent,
            link_of,
            absent_of,
        }
    }

    /// True when `x` satisfies every constraint exactly.
    fn holds(&self, x: &[Point]) -> bool {
        self.links.iter().all(|&(a, b, lo, hi)| {
            let d = dist(x[a], x[b]);
            lo <= d && d <= hi
        }) && self.absent.iter().all(|&(a, b, d)| dist(x[a], x[b]) > d)
    }
}

/// The flipped side to reach: i relative to o–p, times the sign of a
/// reference triangle (o, p, q).
struct Target {
    o: usize,
    p: usize,
    i: usize,
    frame: [usize; 3],
    /// The sign `orient(o, p, i) · sign(orient(frame))` must take.
    sign: f64,
    margin: f64,
}

impl Target {
    fn reached(&self, x: &[Point]) -> bool {
        let f = orient(x[self.frame[0]], x[self.frame[1]], x[self.frame[2]]).signum();
        let h = orient(x[self.o], x[self.p], x[self.i]) / dist(x[self.o], x[self.p]);
        self.sign * f * h > 0.0
    }
}

/// Residuals (hinges) and their Jacobian over the moving nodes.
fn residuals(
    c: &Constraints,
    t: &Target,
    x: &[Point],
    moving: &[usize],
    slot: &HashMap<usize, usize>,
    shrink: f64,
) -> (Vec<f64>, Vec<Vec<(usize, f64)>>) {
    let (mut r, mut jac) = (Vec::new(), Vec::new());
    let mut seen_link = vec![false; c.links.len()];
    let mut seen_absent = vec![false; c.absent.len()];
    let pair = |a: usize, b: usize, v: f64, sign: f64, r: &mut Vec<f64>, jac: &mut Vec<_>| {
        let d = dist(x[a], x[b]).max(1e-12);
        let u = [(x[a][0] - x[b][0]) / d, (x[a][1] - x[b][1]) / d];
        let mut row = Vec::new();
        if let Some(&k) = slot.get(&a) {
            row.push((2 * k, sign * u[0]));
            row.push((2 * k + 1, sign * u[1]));
        }
        if let Some(&k) = slot.get(&b) {
            row.push((2 * k, -sign * u[0]));
            row.push((2 * k + 1, -sign * u[1]));
        }
        r.push(v);
        jac.push(row);
    };
    for &m in moving {
        for &e in &c.link_of[m] {
            if std::mem::replace(&mut seen_link[e], true) {
                continue;
            }
            let (a, b, lo, hi) = c.links[e];
            let d = dist(x[a], x[b]);
            if d > hi - shrink {
                pair(a, b, d - (hi - shrink), 1.0, &mut r, &mut jac);
            } else if d < lo + shrink {
                pair(a, b, (lo + shrink) - d, -1.0, &mut r, &mut jac);
            }
        }
        for &e in &c.absent_of[m] {
            if std::mem::replace(&mut seen_absent[e], true) {
                continue;
            }
            let (a, b, lo) = c.absent[e];
            let d = dist(x[a], x[b]);
            if d < lo + shrink {
                pair(a, b, (lo + shrink) - d, -1.0, &mut r, &mut jac);
            }
        }
    }
    // The side: s·f·h ≥ margin, h the signed distance of i from o–p.
    let f = orient(x[t.frame[0]], x[t.frame[1]], x[t.frame[2]]).signum();
    let (o, p, i) = (x[t.o], x[t.p], x[t.i]);
    let l = dist(o, p).max(1e-12);
    let h = orient(o, p, i) / l;
    let g = t.sign * f;
    if g * h < t.margin {
        // The partials of orient/l with l held: only a search direction
        // (a witness is re-checked exactly), so the missing ∂l terms only
        // slow the search.
        let n = [-(p[1] - o[1]) / l, (p[0] - o[0]) / l];
        let mut row = Vec::new();
        let mut add = |node: usize, gx: f64, gy: f64| {
            if let Some(&k) = slot.get(&node) {
                row.push((2 * k, -g * gx));
                row.push((2 * k + 1, -g * gy));
            }
        };
        add(t.i, n[0], n[1]);
        add(t.o, (p[1] - i[1]) / l, (i[0] - p[0]) / l);
        add(t.p, (i[1] - o[1]) / l, (o[0] - i[0]) / l);
        r.push(t.margin - g * h);
        jac.push(row);
    }
    (r, jac)
}

/// Levenberg–Marquardt from `x` moving `moving`; the witness if one is
/// reached and re-checked.
fn search(c: &Constraints, t: &Target, mut x: Vec<Point>, moving: &[usize]) -> Option<Vec<Point>> {
    let slot: HashMap<usize, usize> = moving.iter().enumerate().map(|(k, &m)| (m, k)).collect();
    let nv = 2 * moving.len();
    let shrink = 1e-9 * (1.0 + t.margin);
    let cost = |x: &[Point]| {
        let (r, _) = residuals(c, t, x, moving, &slot, shrink);
        r.iter().map(|v| v * v).sum::<f64>()
    };
    let mut lambda = 1e-3;
    let mut f0 = cost(&x);
    for _ in 0..300 {
        if f0 == 0.0 {
            break;
        }
        let (r, jac) = residuals(c, t, &x, moving, &slot, shrink);
        let mut jtj = DMatrix::<f64>::zeros(nv, nv);
        let mut jtr = DVector::<f64>::zeros(nv);
        for (row, &v) in jac.iter().zip(&r) {
            for &(a, ga) in row {
                jtr[a] += ga * v;
                for &(b, gb) in row {
                    jtj[(a, b)] += ga * gb;
                }
            }
        }
        let mut improved = false;
        for _ in 0..12 {
            let mut m = jtj.clone();
            for k in 0..nv {
                m[(k, k)] += lambda * (1.0 + jtj[(k, k)]);
            }
            let Some(ch) = m.cholesky() else {
                lambda *= 10.0;
                continue;
            };
            let step = ch.solve(&(-&jtr));
            let mut y = x.clone();
            for (k, &node) in moving.iter().enumerate() {
                y[node][0] += step[2 * k];
                y[node][1] += step[2 * k + 1];
            }
            let f1 = cost(&y);
            if f1 < f0 {
                x = y;
                f0 = f1;
                lambda = (lambda * 0.3).max(1e-12);
                improved = true;
                break;
            }
            lambda *= 10.0;
        }
        if !improved {
            break;
        }
    }
    (c.holds(&x) && t.reached(&x)).then_some(x)
}

/// Nodes within `hops` links of `i`.
fn ball(net: &Network, i: usize, hops: usize) -> Vec<usize> {
    let mut seen = vec![false; net.len()];
    let mut frontier = vec![i];
    seen[i] = true;
    for _ in 0..hops {
        let mut next = Vec::new();
        for &v in &frontier {
            for &(w, _) in net.neighbors(v) {
                if !std::mem::replace(&mut seen[w], true) {
                    next.push(w);
                }
            }
        }
        frontier = next;
    }
    (0..net.len()).filter(|&v| seen[v]).collect()
}

/// A witness for the target, if the search finds one.
fn witness(net: &Network, c: &Constraints, truth: &[Point], t: &Target) -> Option<Vec<Point>> {
    let (o, p) = (truth[t.o], truth[t.p]);
    let side = |v: usize| orient(o, p, truth[v]).signum();
    let si = side(t.i);
    let mut starts: Vec<Vec<Point>> = Vec::new();
    let mut one = truth.to_vec();
    one[t.i] = reflect(truth[t.i], o, p);
    starts.push(one);
    let half: Vec<Point> = (0..truth.len())
        .map(|v| {
            if side(v) == si {
                reflect(truth[v], o, p)
            } else {
                truth[v]
            }
        })
        .collect();
    let rest: Vec<Point> = (0..truth.len())
        .map(|v| {
            if side(v) == -si {
                reflect(truth[v], o, p)
            } else {
                truth[v]
            }
        })
        .collect();
    starts.push(half);
    starts.push(rest);
    let all: Vec<usize> = (0..truth.len()).collect();
    for moving in [ball(net, t.i, 3), all] {
        for x in &starts {
            // Nodes that do not move stay where the start put them; a
            // start that moved them is only used with every node moving.
            if moving.len() < truth.len()
                && (0..truth.len()).any(|v| x[v] != truth[v] && !moving.contains(&v))
            {
                continue;
            }
            if let Some(w) = search(c, t, x.clone(), &moving) {
                return Some(w);
            }
        }
    }
    None
}

/// True when `x` puts i on the other side of o–p relative to q than the
/// truth does: a claim "i is on q's side (or not)" is then wrong in one of
/// the two.
fn refutes(x: &[Point], truth: &[Point], [o, p, q]: [usize; 3], i: usize) -> bool {
    let rel = |y: &[Point]| orient(y[o], y[p], y[i]).signum() * orient(y[o], y[p], y[q]).signum();
    rel(x) != rel(truth)
}

/// What the search found for one base (o, p) of one node.
#[derive(Default)]
struct BaseSearch {
    witnesses: Vec<Vec<Point>>,
    /// A q no witness was found for: the side relative to it may be
    /// certifiable.
    open: Option<usize>,
    searches: usize,
}

impl BaseSearch {
    /// True when some q of `qs` has no witness: a method could certify
    /// i's side of o–p relative to it. Searches only for the q the
    /// witnesses so far do not refute.
    fn decidable(
        &mut self,
        net: &Network,
        c: &Constraints,
        truth: &[Point],
        [o, p, i]: [usize; 3],
        qs: &[usize],
        margin: f64,
    ) -> bool {
        if self.open.is_some() {
            return true;
        }
        for &q in qs {
            if q == o || q == p || q == i {
                continue;
            }
            if self
                .witnesses
                .iter()
                .any(|x| refutes(x, truth, [o, p, q], i))
            {
                continue;
            }
            let t = Target {
                o,
                p,
                i,
                frame: [o, p, q],
                sign: -orient(truth[o], truth[p], truth[i]).signum()
                    * orient(truth[o], truth[p], truth[q]).signum(),
                margin,
            };
            self.searches += 1;
            match witness(net, c, truth, &t) {
                Some(x) => self.witnesses.push(x),
                None => {
                    self.open = Some(q);
                    return true;
                }
            }
        }
        false
    }
}

#[derive(Default, Clone, Copy)]
struct Tally {
    nodes: usize,
    afala: usize,
    ceiling: usize,
    undecidable: usize,
    too_few: usize,
    searched: usize,
    witnesses: usize,
    checked: usize,
    /// Of those, decided by the joint criterion, and through its chain.
    checked_joint: usize,
    checked_chain: usize,
    promise_broken: usize,
    /// First-wave nodes decided by the links among afala's nodes, by those
    /// and the absent links, by all the measurements only.
    first_wave: [usize; 3],
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: coverage_ceiling RADIUS DELTA [INSTANCES] [SWEEP_SEED]";
    let (r, delta): (f64, f64) = (
        a.first().ok_or(usage)?.parse()?,
        a.get(1).ok_or(usage)?.parse()?,
    );
    let instances: u64 = a.get(2).map_or(Ok(100), |s| s.parse())?;
    let base: u64 = a.get(3).map_or(Ok(1), |s| s.parse())?;
    let check = std::env::var("AFALA_CHECK").is_ok_and(|v| v == "1");
    let classify = std::env::var("AFALA_CLASSIFY").is_ok_and(|v| v == "1");
    let spec = SweepSpec::paper(Figure::Fig6);
    let point = spec
        .point(&format!("r = {r}"), delta)
        .ok_or("no such Fig. 6 point")?;
    let start = std::time::Instant::now();
    let tallies: Vec<Tally> = (0..instances)
        .into_par_iter()
        .filter_map(|k| {
            let seed = instance_seed(base, point.index as u64, k);
            let inst = Instance::generate(&point.config, seed).ok()?;
            let initial = inst.initial(TriangleChoice::Special, seed);
            let res = afala_estimate::localizer(Default::default()).localize_from(&inst.network, initial).ok()?;
            let net = &inst.network;
            let truth = &inst.scenario.positions;
            let c = Constraints::of(net);
            let n = net.len();
            let frame = res.initial;
            let margin = 1e-3 * net.eps().max(1e-3);
            let mut tally = Tally {
                nodes: n,
                afala: res.localized(),
                ..Tally::default()
            };
            if check {
                // The promise, searched: i on the other side of its
                // reference's line relative to its reference's q.
                for i in 0..n {
                    if let Some(pv) = res.provenance(i) {
                        let [o, p, q] = pv.reference;
                        tally.checked += 1;
                        tally.checked_joint += usize::from(pv.joint.is_some());
                        tally.checked_chain += usize::from(!pv.chain.is_empty());
                        let mut b = BaseSearch::default();
                        if !b.decidable(net, &c, truth, [o, p, i], &[q], margin) {
                            tally.promise_broken += 1;
                            eprintln!("seed {seed} node {i}: a witness against its reference {:?}", pv.reference);
                        }
                    }
                }
            }
            let mut placed = vec![false; n];
            for v in frame {
                placed[v] = true;
            }
            let mut bases: HashMap<(usize, usize, usize), BaseSearch> = HashMap::new();
            loop {
                let mut changed = false;
                for i in 0..n {
                    if placed[i] {
                        continue;
                    }
                    let near: Vec<usize> = net
                        .neighbors(i)
                        .iter()
                        .map(|&(w, _)| w)
                        .filter(|&w| placed[w])
                        .collect();
                    if near.len() < 2 {
                        continue;
                    }
                    let qs: Vec<usize> = (0..n).filter(|&v| placed[v]).collect();
                    let decidable = res.estimates[i].is_some()
                        || near.iter().enumerate().any(|(x, &o)| {
                            near[x + 1..].iter().any(|&p| {
                                bases.entry((i, o, p)).or_default().decidable(
                                    net,
                                    &c,
                                    truth,
                                    [o, p, i],
                                    &qs,
                                    margin,
                                )
                            })
                        });
                    if decidable {
                        placed[i] = true;
                        changed = true;
                    }
                }
                if !changed {
                    break;
                }
            }
            tally.searched = bases.values().map(|b| b.searches).sum();
            tally.witnesses = bases.values().map(|b| b.witnesses.len()).sum();
            if classify {
                // The first wave: ambiguous for afala with two placed
                // neighbours, decidable for the ceiling on a base of
                // afala's nodes. Which measurements decide it: those among
                // afala's nodes and i (with or without the absent links),
                // or only all of them?
                let bb = BiBoundary::new(net);
                let mut keep: Vec<bool> = res.estimates.iter().map(|e| e.is_some()).collect();
                let qs: Vec<usize> = (0..n).filter(|&v| keep[v]).collect();
                for i in 0..n {
                    let near: Vec<usize> = net
                        .neighbors(i)
                        .iter()
                        .map(|&(w, _)| w)
                        .filter(|&w| res.estimates[w].is_some())
                        .collect();
                    if res.estimates[i].is_some() || near.len() < 2 {
                        continue;
                    }
                    let open: Vec<(usize, usize)> = near
                        .iter()
                        .enumerate()
                        .flat_map(|(x, &o)| near[x + 1..].iter().map(move |&p| (o, p)))
                        .filter(|&(o, p)| bases.get(&(i, o, p)).is_some_and(|b| b.open.is_some()))
                        .collect();
                    if open.is_empty() {
                        continue;
                    }
                    keep[i] = true;
                    let with = Constraints::among(net, &keep, true);
                    let without = Constraints::among(net, &keep, false);
                    keep[i] = false;
                    let by = |cc: &Constraints| {
                        open.iter().any(|&(o, p)| {
                            BaseSearch::default().decidable(net, cc, truth, [o, p, i], &qs, margin)
                        })
                    };
                    let class = if by(&without) {
                        0
                    } else if by(&with) {
                        1
                    } else {
                        2
                    };
                    tally.first_wave[class] += 1;
                    if class == 1 {
                        // Which absent links refute i's mirror image.
                        for &(o, p) in &open {
                            let m = reflect(truth[i], truth[o], truth[p]);
                            for &(a, b, d) in &with.absent {
                                let v = if a == i { b } else if b == i { a } else { continue };
                                if dist(m, truth[v]) < d {
                                    // What Theorem 1 on (o, p, v) says, when v
                                    // is a common neighbour of o and p.
                                    let single = Provenance::config_from_network(net, &bb, [o, p, v], i)
                                        .and_then(|cfg| Exact::default().decide(&cfg).ok());
                                    eprintln!("  single check on ({o}, {p}, {v}): {single:?}");
                                    eprintln!(
                                        "  base ({o}, {p}): mirror {:.2} inside D {:.2} of {v} (linked to o {}, p {}; true distance {:.2})",
                                        dist(m, truth[v]),
                                        d,
                                        net.adjacent(v, o),
                                        net.adjacent(v, p),
                                        dist(truth[i], truth[v])
                                    );
                                }
                            }
                        }
                    }
                    eprintln!(
                        "seed {seed} node {i}: degree {}, {} placed neighbours, {} open bases, class {class}",
                        net.degree(i),
                        near.len(),
                        open.len()
                    );
                }
            }
            tally.ceiling = placed.iter().filter(|&&p| p).count();
            for i in 0..n {
                if placed[i] {
                    continue;
                }
                let near = net.neighbors(i).iter().filter(|&&(w, _)| placed[w]).count();
                if near < 2 {
                    tally.too_few += 1;
                } else {
                    tally.undecidable += 1;
                }
            }
            Some(tally)
        })
        .collect();
    let sum = tallies.iter().fold(Tally::default(), |s, t| Tally {
        nodes: s.nodes + t.nodes,
        afala: s.afala + t.afala,
        ceiling: s.ceiling + t.ceiling,
        undecidable: s.undecidable + t.undecidable,
        too_few: s.too_few + t.too_few,
        searched: s.searched + t.searched,
        witnesses: s.witnesses + t.witnesses,
        checked: s.checked + t.checked,
        checked_joint: s.checked_joint + t.checked_joint,
        checked_chain: s.checked_chain + t.checked_chain,
        promise_broken: s.promise_broken + t.promise_broken,
        first_wave: [0, 1, 2].map(|k| s.first_wave[k] + t.first_wave[k]),
    });
    let nets = tallies.len().max(1) as f64;
    let frac = |v: usize| v as f64 / sum.nodes.max(1) as f64;
    println!(
        "r = {r}, δ = {delta}, {} networks (sweep seed {base}): afala {:.4}, ceiling {:.4}",
        tallies.len(),
        frac(sum.afala),
        frac(sum.ceiling)
    );
    println!(
        "outside the ceiling per network: {:.2} with a witness on every base, {:.2} with fewer than two placed neighbours",
        sum.undecidable as f64 / nets,
        sum.too_few as f64 / nets
    );
    println!(
        "searches {} ({} found a witness); {} of afala's own references searched ({} joint, {} through the chain), {} witnesses there; {:.1} s",
        sum.searched,
        sum.witnesses,
        sum.checked,
        sum.checked_joint,
        sum.checked_chain,
        sum.promise_broken,
        start.elapsed().as_secs_f64()
    );
    if classify {
        println!(
            "first wave (ambiguous for afala, no witness on some base): {} by the links among afala's nodes and i, {} with their absent links too, {} only with the other nodes' measurements",
            sum.first_wave[0], sum.first_wave[1], sum.first_wave[2]
        );
    }
    Ok(())
}

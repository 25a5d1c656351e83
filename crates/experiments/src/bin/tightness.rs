//! Measures how far the certified bounds lie from the best sampled extremes,
//! in units of ε, at the paper's scales (distances 5–40).
//!
//! `cargo run --release -p afala-experiments --bin tightness [-- CONFIGS SAMPLES]`
//!
//! For each random feasible configuration, points are sampled densely on the
//! boundary of the exact regions (two of ρ, x, t pinned at interval ends) and
//! inside; the sampled max (min) pair distance is a lower (upper) estimate
//! of the true max (min), so `reported − sampled` over-estimates the
//! looseness.

use afala_geom::{DistanceBounds, Region, Ring, Side, SweptRing, Tolerance};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn sample(
    ring: &Ring,
    sr: &SweptRing,
    lower: bool,
    n: usize,
    rng: &mut ChaCha8Rng,
) -> Vec<[f64; 2]> {
    let mut out = Vec::with_capacity(n);
    let mut tries = 0;
    while out.len() < n && tries < 50 * n {
        tries += 1;
        let mut v = [
            rng.random_range(ring.band().inner()..=ring.band().outer()),
            rng.random_range(sr.from()..=sr.to()),
            rng.random_range(sr.band().inner()..=sr.band().outer()),
        ];
        // Pin one or two parameters to an end: the boundary of the region.
        let pins = rng.random_range(1..=2);
        for _ in 0..pins {
            let k = rng.random_range(0..3);
            let end = rng.random_bool(0.5);
            v[k] = match (k, end) {
                (0, false) => ring.band().inner(),
                (0, true) => ring.band().outer(),
                (1, false) => sr.from(),
                (1, true) => sr.to(),
                (_, false) => sr.band().inner(),
                (_, true) => sr.band().outer(),
            };
        }
        let [rho, x, t] = v;
        if rho <= 0.0 {
            continue;
        }
        if let Some(z) = afala_geom::apex(rho, x, t, lower) {
            out.push(z);
        }
    }
    out
}

/// Uniform points of the bounding box that the exact predicate accepts.
fn scatter(
    r: &Region,
    inside: &dyn Fn([f64; 2]) -> bool,
    n: usize,
    rng: &mut ChaCha8Rng,
) -> Vec<[f64; 2]> {
    let Some((mn, mx)) = r.bounding_box() else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for _ in 0..20 * n {
        let z = [
            rng.random_range(mn[0]..=mx[0]),
            rng.random_range(mn[1]..=mx[1]),
        ];
        if inside(z) {
            out.push(z);
        }
    }
    out
}

/// Hill climbing of `sign · |u − v|` over u, v inside the exact regions.
fn climb(
    (mut u, mut v): ([f64; 2], [f64; 2]),
    mut step: f64,
    sign: f64,
    in_u: &dyn Fn([f64; 2]) -> bool,
    in_v: &dyn Fn([f64; 2]) -> bool,
    rng: &mut ChaCha8Rng,
) -> f64 {
    let d = |u: [f64; 2], v: [f64; 2]| (u[0] - v[0]).hypot(u[1] - v[1]);
    let mut best = d(u, v);
    for _ in 0..60 {
        for _ in 0..100 {
            let mv = |p: [f64; 2], rng: &mut ChaCha8Rng| {
                [
                    p[0] + step * rng.random_range(-1.0..1.0),
                    p[1] + step * rng.random_range(-1.0..1.0),
                ]
            };
            let (nu, nv) = if rng.random_bool(0.5) {
                (mv(u, rng), v)
            } else {
                (u, mv(v, rng))
            };
            if in_u(nu) && in_v(nv) && sign * d(nu, nv) > sign * best {
                best = d(nu, nv);
                u = nu;
                v = nv;
            }
        }
        step *= 0.8;
    }
    best
}

fn main() {
    let args: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let configs = args.first().copied().unwrap_or(200);
    let n = args.get(1).copied().unwrap_or(1500);
    println!(
        "| ε | pairs | max gap / ε: median | p99 | worst | min gap / ε: median | p99 | worst | vertices (median) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for eps in [0.02f64, 0.2, 1.0, 3.0] {
        let mut rng = ChaCha8Rng::seed_from_u64(eps.to_bits());
        let (mut gmax, mut gmin, mut verts) = (Vec::new(), Vec::new(), Vec::new());
        while gmax.len() < configs {
            let op: f64 = rng.random_range(10.0..40.0);
            let pt = |rng: &mut ChaCha8Rng| {
                let a: f64 = rng.random_range(0.2..2.9);
                let r: f64 = rng.random_range(5.0..40.0);
                (r * a.cos(), r * a.sin())
            };
            let (q, i) = (pt(&mut rng), pt(&mut rng));
            let d = |p: (f64, f64), c: f64| (p.0 - c).hypot(p.1);
            let mut noisy = |v: f64| (v + rng.random_range(-eps..eps)).max(0.0);
            let (op_m, oq, pq, oi, pi) = (
                noisy(op),
                noisy(d(q, 0.0)),
                noisy(d(q, op)),
                noisy(d(i, 0.0)),
                noisy(d(i, op)),
            );
            if op_m <= eps {
                continue;
            }
            let s = (op_m - eps, op_m + eps);
            let rq_ring = Ring::new([0.0, 0.0], oq, eps).unwrap();
            let rq_sr = SweptRing::new(s.0, s.1, pq, eps).unwrap();
            let ri_ring = Ring::new([0.0, 0.0], oi, eps).unwrap();
            let ri_sr = SweptRing::new(s.0, s.1, pi, eps).unwrap();
            let rq = Region::new(&rq_ring, &rq_sr, Side::Upper, Tolerance::default()).unwrap();
            for lower in [false, true] {
                let side = if lower { Side::Lower } else { Side::Upper };
                let ri = Region::new(&ri_ring, &ri_sr, side, Tolerance::default()).unwrap();
                let Some(b) = DistanceBounds::between(&rq, &ri) else {
                    continue;
                };
                let sq = sample(&rq_ring, &rq_sr, false, n, &mut rng);
                let si = sample(&ri_ring, &ri_sr, lower, n, &mut rng);
                let inside_q =
                    |z: [f64; 2]| rq_ring.contains(z) && rq_sr.contains(z) && z[1] >= 0.0;
                let inside_i = |z: [f64; 2]| {
                    ri_ring.contains(z)
                        && ri_sr.contains(z)
                        && if lower { z[1] <= 0.0 } else { z[1] >= 0.0 }
                };
                let mut sq = sq;
                let mut si = si;
                sq.extend(scatter(&rq, &inside_q, n, &mut rng));
                si.extend(scatter(&ri, &inside_i, n, &mut rng));
                let (mut smax, mut smin) = (0.0f64, f64::INFINITY);
                let (mut amax, mut amin) = (([0.0; 2], [0.0; 2]), ([0.0; 2], [0.0; 2]));
                for u in &sq {
                    for v in &si {
                        let dd = (u[0] - v[0]).hypot(u[1] - v[1]);
                        if dd > smax {
                            smax = dd;
                            amax = (*u, *v);
                        }
                        if dd < smin {
                            smin = dd;
                            amin = (*u, *v);
                        }
                    }
                }
                // Polish the extreme pairs by hill climbing inside the exact regions.
                let step0 = 4.0 * eps;
                smax = climb(amax, step0, 1.0, &inside_q, &inside_i, &mut rng);
                smin = climb(amin, step0, -1.0, &inside_q, &inside_i, &mut rng);
                assert!(
                    b.max >= smax && b.min <= smin,
                    "enclosure violated: {b:?} vs [{smin}, {smax}]"
                );
                if std::env::var("DEBUG").is_ok()
                    && ((b.max - smax) / eps > 0.2 || (smin - b.min) / eps > 0.2)
                {
                    eprintln!(
                        "eps {eps} op {op_m} oq {oq} pq {pq} oi {oi} pi {pi} lower {lower}: {b:?} sampled [{smin}, {smax}] rq {:?} {} ri {:?} {} rqbox {:?} sqbox {:?}",
                        rq.construction(),
                        rq.vertex_count(),
                        ri.construction(),
                        ri.vertex_count(),
                        rq.bounding_box(),
                        sq.iter().fold(
                            ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
                            |(mn, mx), p| (
                                [mn[0].min(p[0]), mn[1].min(p[1])],
                                [mx[0].max(p[0]), mx[1].max(p[1])]
                            )
                        )
                    );
                }
                gmax.push((b.max - smax) / eps);
                gmin.push((smin - b.min) / eps);
                verts.push((rq.vertex_count() + ri.vertex_count()) as f64 / 2.0);
            }
        }
        let stats = |v: &mut Vec<f64>| {
            v.sort_by(f64::total_cmp);
            let at = |p: f64| v[((v.len() - 1) as f64 * p).round() as usize];
            (at(0.5), at(0.99), *v.last().unwrap())
        };
        let (a, b, c) = stats(&mut gmax);
        let (d, e, f) = stats(&mut gmin);
        let (vm, _, _) = stats(&mut verts);
        println!(
            "| {eps} | {} | {:.4}% | {:.4}% | {:.4}% | {:.4}% | {:.4}% | {:.4}% | {vm} |",
            gmax.len(),
            100.0 * a,
            100.0 * b,
            100.0 * c,
            100.0 * d,
            100.0 * e,
            100.0 * f
        );
    }
}

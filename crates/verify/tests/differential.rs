//! Differential tests.
//!
//! 1. `Exact` against `Grid` (the paper's sampled test) on the same
//!    configurations from a truth. Disagreements are classified:
//!    - *grid unsound*: Grid decides a side that a witness refutes (a real
//!      configuration within ±ε on the side it excluded);
//!    - *grid incomplete*: Exact decides and Grid does not;
//!    - *exact incomplete*: Grid decides, Exact does not, and no witness
//!      refutes Grid (the certified test is conservative there);
//!    - *contradiction*: both decide, differently; then the truth decides
//!      who is wrong, and it must never be Exact.
//!
//!    Exact is never refuted by a witness or by the truth.
//! 2. geo's `BooleanOps` (i_overlay) against `geo-booleanop`
//!    (Martinez–Rueda, on geo-types 0.6) on the region polygons and on
//!    annulus/capsule/lens polygons like those the regions are built from:
//!    the areas of intersection, difference and union agree to tolerance,
//!    or, where they do not, an independent referee (the area from the
//!    result's boundary by Green's theorem, no overlay) agrees with geo.
//!    geo-booleanop loses area on nearly coincident polygons
//!    (`booleanop_is_the_one_that_errs`); geo has not been wrong yet.

mod common;

use std::sync::Mutex;

use afala_core::criterion::{Criterion, Exact, Grid};
use afala_core::{LocalConfig, Verdict};
use afala_geom::Side;
use afala_verify::cases::cases;
use afala_verify::flip::true_relation;
use afala_verify::witness::{SearchOptions, search};
use common::truth_case;
use proptest::prelude::*;
use proptest::test_runner::TestRunner;

#[derive(Debug, Default, Clone, Copy)]
struct Classes {
    configs: u64,
    agree_decided: u64,
    agree_undecided: u64,
    grid_unsound: u64,
    grid_wrong_vs_truth: u64,
    grid_incomplete: u64,
    exact_incomplete: u64,
    contradictions: u64,
}

fn excluded(v: Verdict) -> Option<Side> {
    match v {
        Verdict::Opposite => Some(Side::Upper),
        Verdict::Same => Some(Side::Lower),
        _ => None,
    }
}

#[test]
fn exact_against_grid() {
    let classes = Mutex::new(Classes::default());
    let mut runner = TestRunner::new(ProptestConfig {
        cases: cases(400),
        failure_persistence: Some(Box::new(
            proptest::test_runner::FileFailurePersistence::Direct(
                "tests/differential.proptest-regressions",
            ),
        )),
        ..ProptestConfig::default()
    });
    let result = runner.run(&truth_case(), |c| {
        let cfg = c.config().unwrap();
        // Grid's polygons resolve about 1e-5 of the radius: below that ε
        // it answers `inconsistent` by construction (see grid.rs).
        if cfg.resolution().unwrap() < 0.01 {
            return Ok(());
        }
        let e = Exact::default().decide(&cfg).unwrap();
        let g = Grid.decide(&cfg).unwrap();
        let truth = true_relation(&c.positions(), [0, 1, 2], 3);
        let strict = SearchOptions {
            min_y: 1e-3 * cfg.resolution().unwrap(),
            ..SearchOptions::default()
        };
        let refuted = |v: Verdict, cfg: &LocalConfig, opts: &SearchOptions| {
            excluded(v).is_some_and(|side| search(cfg, side, opts).is_some())
        };
        // Exact: never refuted by a witness (closed sides) or by the truth.
        prop_assert!(
            !refuted(e.verdict, &cfg, &SearchOptions::default()),
            "exact refuted: {cfg:?} {e:?}"
        );
        if let (true, Some(t)) = (e.verdict.is_decided(), truth) {
            prop_assert_eq!(e.verdict, t, "exact contradicts the truth: {:?}", cfg);
        }
        let mut k = classes.lock().unwrap();
        k.configs += 1;
        if g.verdict.is_decided() && truth.is_some_and(|t| t != g.verdict) {
            k.grid_wrong_vs_truth += 1;
        }
        match (e.verdict.is_decided(), g.verdict.is_decided()) {
            (true, true) if e.verdict == g.verdict => k.agree_decided += 1,
            (true, true) => {
                k.contradictions += 1;
                prop_assert!(refuted(g.verdict, &cfg, &strict) || truth != Some(g.verdict));
            }
            (true, false) => k.grid_incomplete += 1,
            (false, true) => {
                if refuted(g.verdict, &cfg, &strict) {
                    k.grid_unsound += 1;
                } else {
                    k.exact_incomplete += 1;
                }
            }
            (false, false) => k.agree_undecided += 1,
        }
        Ok(())
    });
    let k = *classes.lock().unwrap();
    eprintln!("exact vs grid: {k:?}");
    if let Err(e) = result {
        panic!("{e}");
    }
}

// ---------------------------------------------------------------------
// BooleanOps (i_overlay) against geo-booleanop.

type Rings = Vec<Vec<[f64; 2]>>;

fn shoelace(r: &[[f64; 2]]) -> f64 {
    let n = r.len();
    let mut s = 0.0;
    for k in 0..n {
        let (a, b) = (r[k], r[(k + 1) % n]);
        s += a[0] * b[1] - a[1] * b[0];
    }
    0.5 * s
}

/// Area of polygons given as (exterior, interiors...).
fn area(polys: &[Rings]) -> f64 {
    polys
        .iter()
        .map(|p| {
            let mut a = shoelace(&p[0]).abs();
            for h in &p[1..] {
                a -= shoelace(h).abs();
            }
            a
        })
        .sum()
}

fn to_new(polys: &[Rings]) -> geo::MultiPolygon<f64> {
    geo::MultiPolygon(
        polys
            .iter()
            .map(|p| {
                let ls = |r: &Vec<[f64; 2]>| {
                    geo::LineString(r.iter().map(|c| geo::Coord { x: c[0], y: c[1] }).collect())
                };
                geo::Polygon::new(ls(&p[0]), p[1..].iter().map(ls).collect())
            })
            .collect(),
    )
}

fn from_new(m: &geo::MultiPolygon<f64>) -> Vec<Rings> {
    m.0.iter()
        .map(|p| {
            std::iter::once(p.exterior())
                .chain(p.interiors())
                .map(|r| r.0.iter().map(|c| [c.x, c.y]).collect())
                .collect()
        })
        .collect()
}

fn to_old(polys: &[Rings]) -> geo_types_06::MultiPolygon<f64> {
    geo_types_06::MultiPolygon(
        polys
            .iter()
            .map(|p| {
                let ls = |r: &Vec<[f64; 2]>| {
                    geo_types_06::LineString(
                        r.iter()
                            .map(|c| geo_types_06::Coordinate { x: c[0], y: c[1] })
                            .collect(),
                    )
                };
                geo_types_06::Polygon::new(ls(&p[0]), p[1..].iter().map(ls).collect())
            })
            .collect(),
    )
}

fn from_old(m: &geo_types_06::MultiPolygon<f64>) -> Vec<Rings> {
    m.0.iter()
        .map(|p| {
            std::iter::once(p.exterior())
                .chain(p.interiors().iter())
                .map(|r| r.0.iter().map(|c| [c.x, c.y]).collect())
                .collect()
        })
        .collect()
}

#[derive(Clone, Copy, Debug)]
enum Op {
    Intersection,
    Difference,
    Union,
}

fn with_geo(a: &[Rings], b: &[Rings], op: Op) -> Vec<Rings> {
    use geo::BooleanOps;
    let (a, b) = (to_new(a), to_new(b));
    from_new(&match op {
        Op::Intersection => a.intersection(&b),
        Op::Difference => a.difference(&b),
        Op::Union => a.union(&b),
    })
}

/// `None` when geo-booleanop panics (it has known robustness problems on
/// degenerate input); counted and reported, not a failure of ours.
fn with_booleanop(a: &[Rings], b: &[Rings], op: Op) -> Option<Vec<Rings>> {
    use geo_booleanop::boolean::BooleanOp;
    let (a, b) = (to_old(a), to_old(b));
    std::panic::catch_unwind(move || {
        from_old(&match op {
            Op::Intersection => BooleanOp::intersection(&a, &b),
            Op::Difference => BooleanOp::difference(&a, &b),
            Op::Union => BooleanOp::union(&a, &b),
        })
    })
    .ok()
}

fn extent(polys: &[Rings]) -> f64 {
    polys
        .iter()
        .flatten()
        .flatten()
        .fold(0.0f64, |m, c| m.max(c[0].abs()).max(c[1].abs()))
}

fn perimeter(polys: &[Rings]) -> f64 {
    polys
        .iter()
        .flatten()
        .map(|r| {
            (0..r.len())
                .map(|k| {
                    let (a, b) = (r[k], r[(k + 1) % r.len()]);
                    (a[0] - b[0]).hypot(a[1] - b[1])
                })
                .sum::<f64>()
        })
        .sum()
}

/// Rings with exteriors counter-clockwise and holes clockwise, closing
/// vertices dropped (so Green's theorem over the rings gives the area).
fn oriented(polys: &[Rings]) -> Vec<Vec<[f64; 2]>> {
    let mut out = Vec::new();
    for p in polys {
        for (k, r) in p.iter().enumerate() {
            let mut r = r.clone();
            if r.len() > 1 && r.first() == r.last() {
                r.pop();
            }
            let ccw = shoelace(&r) > 0.0;
            if ccw != (k == 0) {
                r.reverse();
            }
            out.push(r);
        }
    }
    out
}

/// Even–odd membership in a set of rings (valid polygons: holes inside
/// their exteriors, exteriors disjoint).
fn inside_rings(rings: &[Vec<[f64; 2]>], z: [f64; 2]) -> bool {
    let mut inside = false;
    for r in rings {
        for k in 0..r.len() {
            let (a, b) = (r[k], r[(k + 1) % r.len()]);
            if (a[1] > z[1]) != (b[1] > z[1]) {
                let x = a[0] + (z[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
                if z[0] < x {
                    inside = !inside;
                }
            }
        }
    }
    inside
}

/// Where a piece of one operand's boundary lies relative to the other.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Place {
    Inside,
    Outside,
    /// On an edge of the other running the same way (both sets on the
    /// same side of it).
    SharedSame,
    /// On an edge of the other running the opposite way.
    SharedOpposite,
}

/// ½∮(x dy − y dx) over the parts of `from`'s edges that `keep` accepts:
/// each edge is split where it crosses an edge of `other`, and each piece
/// placed by its midpoint (on a collinear edge of `other`, or inside, or
/// outside).
fn boundary_integral(
    from: &[Vec<[f64; 2]>],
    other: &[Vec<[f64; 2]>],
    keep: impl Fn(Place) -> bool,
) -> f64 {
    let scale = from
        .iter()
        .chain(other)
        .flatten()
        .fold(1.0f64, |m, c| m.max(c[0].abs()).max(c[1].abs()));
    let on_edge = 1e-12 * scale;
    let mut sum = 0.0;
    for r in from {
        for k in 0..r.len() {
            let (a, b) = (r[k], r[(k + 1) % r.len()]);
            let d = [b[0] - a[0], b[1] - a[1]];
            let mut ts = vec![0.0, 1.0];
            for o in other {
                for j in 0..o.len() {
                    let (p, q) = (o[j], o[(j + 1) % o.len()]);
                    let e = [q[0] - p[0], q[1] - p[1]];
                    let den = d[0] * e[1] - d[1] * e[0];
                    if den == 0.0 {
                        // Collinear overlaps split where the other edge ends.
                        let len2 = d[0] * d[0] + d[1] * d[1];
                        if len2 > 0.0 {
                            for z in [p, q] {
                                let t = ((z[0] - a[0]) * d[0] + (z[1] - a[1]) * d[1]) / len2;
                                if t > 0.0 && t < 1.0 {
                                    ts.push(t);
                                }
                            }
                        }
                        continue;
                    }
                    let w = [p[0] - a[0], p[1] - a[1]];
                    let t = (w[0] * e[1] - w[1] * e[0]) / den;
                    let u = (w[0] * d[1] - w[1] * d[0]) / den;
                    if (0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u) {
                        ts.push(t);
                    }
                }
            }
            ts.sort_by(f64::total_cmp);
            let at = |t: f64| [a[0] + t * d[0], a[1] + t * d[1]];
            for w in ts.windows(2) {
                if w[1] <= w[0] {
                    continue;
                }
                let z = at(0.5 * (w[0] + w[1]));
                let mut place = None;
                'find: for o in other {
                    for j in 0..o.len() {
                        let (p, q) = (o[j], o[(j + 1) % o.len()]);
                        let e = [q[0] - p[0], q[1] - p[1]];
                        if point_segment_distance(z, p, q) <= on_edge
                            && (d[0] * e[1] - d[1] * e[0]).abs()
                                <= 1e-9 * d[0].hypot(d[1]) * e[0].hypot(e[1])
                        {
                            place = Some(if d[0] * e[0] + d[1] * e[1] > 0.0 {
                                Place::SharedSame
                            } else {
                                Place::SharedOpposite
                            });
                            break 'find;
                        }
                    }
                }
                let place = place.unwrap_or(if inside_rings(other, z) {
                    Place::Inside
                } else {
                    Place::Outside
                });
                if keep(place) {
                    let (u, v) = (at(w[0]), at(w[1]));
                    sum += 0.5 * (u[0] * v[1] - u[1] * v[0]);
                }
            }
        }
    }
    sum
}

fn point_segment_distance(z: [f64; 2], p: [f64; 2], q: [f64; 2]) -> f64 {
    let d = [q[0] - p[0], q[1] - p[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    let t = if len2 > 0.0 {
        (((z[0] - p[0]) * d[0] + (z[1] - p[1]) * d[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (z[0] - p[0] - t * d[0]).hypot(z[1] - p[1] - t * d[1])
}

/// An independent referee for the area of `a op b`, from the boundary of
/// the result by Green's theorem (no overlay): ∂(A∩B) = ∂A inside B plus
/// ∂B inside A; ∂(A∖B) = ∂A outside B plus ∂B inside A, reversed;
/// ∂(A∪B) = ∂A outside B plus ∂B outside A. A boundary piece shared by
/// both, running the same way, bounds the intersection and the union
/// (counted once, from A) but not the difference; running opposite ways,
/// it bounds only the difference (from A).
fn referee_area(a: &[Rings], b: &[Rings], op: Op) -> f64 {
    use Place::*;
    let (ra, rb) = (oriented(a), oriented(b));
    match op {
        Op::Intersection => {
            boundary_integral(&ra, &rb, |p| matches!(p, Inside | SharedSame))
                + boundary_integral(&rb, &ra, |p| p == Inside)
        }
        Op::Difference => {
            boundary_integral(&ra, &rb, |p| matches!(p, Outside | SharedOpposite))
                - boundary_integral(&rb, &ra, |p| p == Inside)
        }
        Op::Union => {
            boundary_integral(&ra, &rb, |p| matches!(p, Outside | SharedSame))
                + boundary_integral(&rb, &ra, |p| p == Outside)
        }
    }
}

/// Compares the two libraries on `a op b`; `Ok(false)` when geo-booleanop
/// panicked. When they disagree, the boundary-integral referee decides:
/// geo (i_overlay, which afala uses) must agree with it; a geo-booleanop
/// error is counted, not failed (it is not ours: on nearly coincident
/// polygons it loses area, see `booleanop_is_the_one_that_errs`).
fn compare(a: &[Rings], b: &[Rings], op: Op) -> Result<bool, TestCaseError> {
    let g = with_geo(a, b, op);
    let Some(m) = with_booleanop(a, b, op) else {
        return Ok(false);
    };
    let (ag, am) = (area(&g), area(&m));
    // i_overlay snaps to a grid of about 2^-29 of the extent: each boundary
    // point moves by a few grid steps, so the area by perimeter × steps.
    let h = extent(a).max(extent(b)).max(1e-300);
    let grid = h * 2f64.powi(-29);
    let tol = 8.0 * grid * (perimeter(a) + perimeter(b)) + 1e-12 * h * h;
    if (ag - am).abs() > tol {
        let r = referee_area(a, b, op);
        prop_assert!(
            (ag - r).abs() <= tol,
            "{op:?}: geo area {ag} vs referee {r} (geo-booleanop {am}, tolerance {tol})"
        );
        eprintln!("{op:?}: geo-booleanop {am} wrong; geo {ag}, referee {r}");
    }
    Ok(true)
}

/// The case proptest found (eps = 0.01, op_len = 5, d_o = d_p = 2, n = 26):
/// two inscribed 26-gons of radius 1.99 whose centres are 0.02 apart.
/// Their intersection, clipped exactly (convex against convex), has area
/// 12.2412618815; geo gives that up to its snapping (1.2·10⁻⁹, within the
/// tolerance of `compare`, 2.6·10⁻⁶), geo-booleanop 12.2401.
#[test]
fn booleanop_is_the_one_that_errs() {
    let disk = |x: f64| -> Vec<Rings> { vec![vec![circle([x, 0.0], 1.99, 26, false)]] };
    let (a, b) = (disk(4.99), disk(5.01));
    let g = area(&with_geo(&a, &b, Op::Intersection));
    let r = referee_area(&a, &b, Op::Intersection);
    assert!((r - 12.241_261_881_5).abs() < 1e-10, "referee {r}");
    assert!((r - g).abs() < 1e-6, "referee {r} vs geo {g}");
    if let Some(m) = with_booleanop(&a, &b, Op::Intersection) {
        let m = area(&m);
        assert!(
            (m - g).abs() > 1e-4,
            "geo-booleanop {m} now agrees: drop this note"
        );
    }
    // The referee on the other operations of the same pair.
    let (ua, da) = (
        area(&with_geo(&a, &b, Op::Union)),
        area(&with_geo(&a, &b, Op::Difference)),
    );
    assert!((referee_area(&a, &b, Op::Union) - ua).abs() < 1e-6);
    assert!((referee_area(&a, &b, Op::Difference) - da).abs() < 1e-6);
}

fn region_rings(r: &afala_geom::Region) -> Vec<Rings> {
    from_new(r.polygons())
}

/// A circumscribed regular n-gon of radius `r` around `c`.
fn circle(c: [f64; 2], r: f64, n: usize, outer: bool) -> Vec<[f64; 2]> {
    let step = std::f64::consts::TAU / n as f64;
    let rr = if outer { r / (0.5 * step).cos() } else { r };
    (0..n)
        .map(|k| {
            let t = k as f64 * step;
            [c[0] + rr * t.cos(), c[1] + rr * t.sin()]
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(150), ..ProptestConfig::default() })]

    /// The regions Exact builds: R_q against R_i (same side and mirrored).
    #[test]
    fn booleanops_agree_on_region_polygons(c in truth_case()) {
        let cfg = c.config().unwrap();
        let (rq, ri) = Exact::default().regions(&cfg).unwrap();
        if rq.is_empty() || ri.is_empty() {
            return Ok(());
        }
        let (a, b, bm) = (region_rings(&rq), region_rings(&ri), region_rings(&ri.mirrored()));
        for op in [Op::Intersection, Op::Difference, Op::Union] {
            compare(&a, &b, op)?;
            compare(&a, &bm, op)?;
        }
    }

    /// The primitives: an annulus (outer circumscribed polygon with an
    /// inscribed hole) against a capsule (hull of two circumscribed
    /// polygons) and a lens (two inscribed polygons intersected), as in
    /// the window/capsule/lens construction.
    #[test]
    fn booleanops_agree_on_ring_capsule_lens(
        eps in 0.01f64..2.0,
        op_len in 5.0f64..40.0,
        d_o in 2.0f64..40.0,
        d_p in 2.0f64..40.0,
        n in 24usize..400,
    ) {
        let annulus: Vec<Rings> = vec![vec![
            circle([0.0, 0.0], d_o + eps, n, true),
            circle([0.0, 0.0], (d_o - eps).max(0.1), n, false).into_iter().rev().collect(),
        ]];
        let (s0, s1) = (op_len - eps, op_len + eps);
        let mut pts = circle([s0, 0.0], d_p + eps, n, true);
        pts.extend(circle([s1, 0.0], d_p + eps, n, true));
        let capsule: Vec<Rings> = vec![vec![hull(pts)]];
        let disk0: Vec<Rings> = vec![vec![circle([s0, 0.0], (d_p - eps).max(0.1), n, false)]];
        let disk1: Vec<Rings> = vec![vec![circle([s1, 0.0], (d_p - eps).max(0.1), n, false)]];
        compare(&annulus, &capsule, Op::Intersection)?;
        compare(&disk0, &disk1, Op::Intersection)?;
        let lens = with_geo(&disk0, &disk1, Op::Intersection);
        let cut = with_geo(&annulus, &capsule, Op::Intersection);
        if !lens.is_empty() && !cut.is_empty() {
            compare(&cut, &lens, Op::Difference)?;
        }
        compare(&annulus, &capsule, Op::Difference)?;
        compare(&annulus, &capsule, Op::Union)?;
    }
}

fn hull(mut pts: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    pts.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    pts.dedup();
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut lower: Vec<[f64; 2]> = Vec::new();
    for &p in &pts {
        while lower.len() >= 2 && cross(lower[lower.len() - 2], lower[lower.len() - 1], p) <= 0.0 {
            lower.pop();
        }
        lower.push(p);
    }
    let mut upper: Vec<[f64; 2]> = Vec::new();
    for &p in pts.iter().rev() {
        while upper.len() >= 2 && cross(upper[upper.len() - 2], upper[upper.len() - 1], p) <= 0.0 {
            upper.pop();
        }
        upper.push(p);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

/// The paper's method has counterexamples and ours has none: the searches
/// behind docs/counterexamples.md, at a CI-sized count.
#[test]
fn grid_counterexamples_exist_and_exact_has_none() {
    use afala_verify::counterexample::{random_search, theorem1_constructed};
    let (cases, t1) = theorem1_constructed(48, 1, 0.1);
    assert_eq!(t1.exact_refuted, 0, "{t1:?}");
    assert!(t1.refuted > 0, "no Grid counterexample in {t1:?}");
    for c in &cases {
        assert!(
            c.witness
                .verify(&c.cfg, c.excluded, 1e-3 * c.cfg.resolution().unwrap())
        );
        assert_eq!(Grid.decide(&c.cfg).unwrap().verdict, c.grid.verdict);
        assert_ne!(
            Exact::default().decide(&c.cfg).unwrap().verdict,
            Verdict::Opposite
        );
    }
    let (_, r) = random_search(200, 2);
    assert_eq!(r.exact_refuted, 0, "{r:?}");
}

//! (a) Enclosure for local configurations: the bounds `Exact::decide`
//! reports contain every distance between points sampled inside the exact
//! regions (checked with the exact membership predicates), every sampled
//! point lies inside the outer polygons, a region reported empty has no
//! sampled point, and the true q–i distance lies in the bounds of the true
//! side.
//!
//! `AFALA_VERIFY_CASES` raises the case counts.

mod common;

use afala_core::criterion::{Criterion, Exact};
use afala_core::point::dist;
use afala_core::{Decision, LocalConfig};
use afala_geom::DistanceBounds;
use afala_verify::cases::cases;
use afala_verify::exact::of_config;
use common::{free_config, tangent_config, truth_case};
use proptest::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn check_side(
    label: &str,
    bounds: Option<DistanceBounds>,
    sq: &[[f64; 2]],
    si: &[[f64; 2]],
) -> Result<(), TestCaseError> {
    if sq.is_empty() || si.is_empty() {
        return Ok(());
    }
    let Some(b) = bounds else {
        return Err(TestCaseError::fail(format!(
            "{label}: reported empty, but R_q has {:?} and R_i has {:?}",
            sq[0], si[0]
        )));
    };
    prop_assert!(
        b.min >= 0.0 && b.min <= b.max && b.max.is_finite(),
        "{label}: {b:?}"
    );
    for u in sq {
        for v in si {
            let d = dist(*u, *v);
            prop_assert!(
                b.contains(d),
                "{label}: distance {d} between exact points {u:?} and {v:?} outside {b:?}"
            );
        }
    }
    Ok(())
}

fn check(cfg: &LocalConfig, seed: u64) -> Result<Decision, TestCaseError> {
    let exact = Exact::default();
    let decision = exact
        .decide(cfg)
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    let (rq_poly, ri_poly) = exact
        .regions(cfg)
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    let [rq, ri_same, ri_opp] = of_config(cfg).expect("valid");
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let sq = rq.samples(100, &mut rng);
    let ss = ri_same.samples(100, &mut rng);
    let so = ri_opp.samples(100, &mut rng);
    let ri_opp_poly = ri_poly.mirrored();
    for (name, poly, pts) in [
        ("R_q", &rq_poly, &sq),
        ("R_i^same", &ri_poly, &ss),
        ("R_i^opp", &ri_opp_poly, &so),
    ] {
        for z in pts {
            prop_assert!(
                poly.contains(*z),
                "{name}: exact point {z:?} outside the polygons ({:?})",
                poly.construction()
            );
        }
    }
    check_side("same", decision.same, &sq, &ss)?;
    check_side("opposite", decision.opposite, &sq, &so)?;
    Ok(decision)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(500), ..ProptestConfig::default() })]

    #[test]
    fn bounds_enclose_sampled_distances_from_truth(c in truth_case(), seed in any::<u64>()) {
        let cfg = c.config().unwrap();
        let decision = check(&cfg, seed)?;
        // The truth itself: q in R_q, i in R_i of its side; |q − i| inside
        // that side's bounds.
        let [rq, ri_same, ri_opp] = of_config(&cfg).unwrap();
        let below = c.i[1] < 0.0;
        let ri = if below { ri_opp } else { ri_same };
        if rq.contains(c.q) && ri.contains(c.i) {
            let b = if below { decision.opposite } else { decision.same };
            let b = b.ok_or_else(|| TestCaseError::fail("true side reported empty"))?;
            let d = dist(c.q, c.i);
            prop_assert!(b.contains(d), "true |q−i| = {d} outside {b:?}");
        }
    }

    #[test]
    fn bounds_enclose_sampled_distances_free(cfg in free_config(), seed in any::<u64>()) {
        check(&cfg, seed)?;
    }

    #[test]
    fn bounds_enclose_sampled_distances_near_tangency(cfg in tangent_config(), seed in any::<u64>()) {
        check(&cfg, seed)?;
    }
}

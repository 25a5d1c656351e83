//! Under `"absent": "unknown"` no decision reads an unmeasured pair as far
//! apart unless the network lists it as out of range: a dropped in-range
//! link that flips a node under the paper's reading flips nothing, and a
//! provenance that used such a fact fails the check against the network.

use afala_core::Verdict;
use afala_core::bi_boundary::BiBoundary;
use afala_core::localizer::Localizer;
use afala_core::network::{AbsentReading, Edge, Network, NetworkError, NetworkSpec};
use afala_core::provenance::Theorem;
use proptest::prelude::*;

/// Signed area of (a, b, c): positive when c is left of a→b.
fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Every pair of `pts` within `range`, measured exactly, but those `drop`
/// names.
fn network(pts: &[[f64; 2]], range: f64, drop: impl Fn(usize, usize) -> bool) -> Vec<Edge> {
    let mut edges = Vec::new();
    for a in 0..pts.len() {
        for b in a + 1..pts.len() {
            let d = (pts[a][0] - pts[b][0]).hypot(pts[a][1] - pts[b][1]);
            if d <= range && !drop(a, b) {
                edges.push(Edge { a, b, distance: d });
            }
        }
    }
    edges
}

/// The nodes whose certified side disagrees with the truth.
fn wrong_sides(net: &Network, pts: &[[f64; 2]]) -> Vec<usize> {
    let Ok(out) = Localizer::default().localize(net) else {
        return Vec::new();
    };
    (0..net.len())
        .filter(|&i| {
            out.provenance(i).is_some_and(|prov| {
                let [o, p, q] = prov.reference;
                let same = orient(pts[o], pts[p], pts[i]) * orient(pts[o], pts[p], pts[q]) > 0.0;
                let claimed = match prov.verdict {
                    Verdict::Same => true,
                    Verdict::Opposite => false,
                    _ => return false,
                };
                prov.step > 1 && same != claimed
            })
        })
        .collect()
}

/// o, p, q and a node i two units from q: its link to q dropped, Theorem 1
/// reads it as at least D_qi ≈ 6.4 away and puts i on the far side.
const UNIT: [[f64; 2]; 4] = [[0.0, 0.0], [10.0, 0.0], [5.0, 6.0], [5.0, 4.0]];

#[test]
fn a_dropped_link_flips_under_out_of_range_and_not_under_unknown() {
    let edges = network(&UNIT, 12.0, |a, b| (a, b) == (2, 3));
    let net = Network::new(4, 0.1, &edges).unwrap();
    assert_eq!(
        wrong_sides(&net, &UNIT),
        vec![3],
        "the paper's reading flips i"
    );
    let unknown = net.with_absent(AbsentReading::Unknown, &[]).unwrap();
    assert_eq!(wrong_sides(&unknown, &UNIT), Vec::<usize>::new());
    let out = Localizer::default().localize(&unknown).unwrap();
    assert!(out.provenance(3).is_none(), "nothing certifies i's side");
}

#[test]
fn a_listed_pair_is_read_as_out_of_range_under_unknown() {
    // i truly far from q (its mirror image), the pair listed as out of range.
    let pts = [[0.0, 0.0], [8.0, 0.0], [4.0, 5.0], [4.0, -3.5]];
    let edges = network(&pts, 8.2, |_, _| false);
    let net = Network::new(4, 0.1, &edges)
        .unwrap()
        .with_absent(AbsentReading::Unknown, &[[3, 2]])
        .unwrap();
    let out = Localizer::default().localize(&net).unwrap();
    let prov = out.provenance(3).expect("Theorem 1 on the listed pair");
    assert_eq!(prov.theorem, Theorem::One);
    assert!(prov.matches_network(&net, &BiBoundary::new(&net), 3));
    assert!(wrong_sides(&net, &pts).is_empty());
    // The same provenance against the network without the list: the fact
    // it used is not granted, so the check fails.
    let bare = net.with_absent(AbsentReading::Unknown, &[]).unwrap();
    assert!(!prov.matches_network(&bare, &BiBoundary::new(&bare), 3));
}

#[test]
fn the_wire_form_keeps_the_reading_and_is_silent_at_the_default() {
    let plain = r#"{"nodes":3,"eps":0.1,"edges":[{"a":0,"b":1,"distance":5.0}]}"#;
    let spec: NetworkSpec = serde_json::from_str(plain).unwrap();
    let net = Network::from_spec(&spec).unwrap();
    assert_eq!(net.absent_reading(), AbsentReading::OutOfRange);
    assert_eq!(serde_json::to_string(&net.to_spec()).unwrap(), plain);
    let given = plain.replace(
        r#""eps":0.1,"#,
        r#""eps":0.1,"absent":"unknown","out_of_range":[[2,0]],"#,
    );
    let net = Network::from_spec(&serde_json::from_str(&given).unwrap()).unwrap();
    assert_eq!(net.absent_reading(), AbsentReading::Unknown);
    assert_eq!(net.out_of_range_pairs(), &[[0, 2]]);
    let back = serde_json::to_string(&net.to_spec()).unwrap();
    assert!(
        back.contains(r#""absent":"unknown","out_of_range":[[0,2]]"#),
        "{back}"
    );
    assert_eq!(
        Network::from_spec(&serde_json::from_str(&back).unwrap()).unwrap(),
        net
    );
}

#[test]
fn bad_absent_input_is_a_clear_error() {
    let with = |extra: &str| {
        let json =
            format!(r#"{{"nodes":3,"eps":0.1,{extra}"edges":[{{"a":0,"b":1,"distance":5.0}}]}}"#);
        serde_json::from_str::<NetworkSpec>(&json)
            .map_err(|e| e.to_string())
            .and_then(|spec| Network::from_spec(&spec).map_err(|e| e.to_string()))
    };
    let err = with(r#""absent":"maybe","#).unwrap_err();
    assert!(err.contains("unknown variant `maybe`"), "{err}");
    assert!(
        err.contains("out_of_range") && err.contains("unknown"),
        "{err}"
    );
    let err = with(r#""out_of_range":[[1,0]],"#).unwrap_err();
    assert!(err.contains("is also a measured edge"), "{err}");
    let net = Network::new(
        3,
        0.1,
        &[Edge {
            a: 0,
            b: 1,
            distance: 5.0,
        }],
    )
    .unwrap();
    let check = |pairs: &[[usize; 2]]| net.clone().with_absent(AbsentReading::Unknown, pairs);
    assert_eq!(
        check(&[[0, 2], [0, 7]]),
        Err(NetworkError::FarPairUnknownNode {
            index: 1,
            a: 0,
            b: 7,
            unknown: 7,
            nodes: 3
        })
    );
    assert_eq!(
        check(&[[2, 2]]),
        Err(NetworkError::FarPairSelf { index: 0, node: 2 })
    );
    assert_eq!(
        check(&[[1, 2], [0, 2], [2, 1]]),
        Err(NetworkError::FarPairDuplicate {
            index: 2,
            first: 0,
            a: 2,
            b: 1
        })
    );
    assert!(with(r#""out_of_range":[[0,2]],"absent":"unknown","#).is_ok());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// Random networks with a fraction of their in-range links dropped and
    /// read as `unknown`: every certified side is the true one, and every
    /// provenance re-checks against the network.
    #[test]
    fn dropped_links_under_unknown_never_flip(
        points in prop::collection::vec((0.0..40.0f64, 0.0..40.0f64), 8..24),
        drops in prop::collection::vec(any::<bool>(), 300),
        range in 12.0..22.0f64,
    ) {
        let pts: Vec<[f64; 2]> = points.iter().map(|&(x, y)| [x, y]).collect();
        let drop = |a: usize, b: usize| drops[(a * 31 + b) % drops.len()] && (a + b).is_multiple_of(3);
        let edges = network(&pts, range, drop);
        let Ok(net) = Network::new(pts.len(), 0.05, &edges) else { return Ok(()) };
        let net = net.with_absent(AbsentReading::Unknown, &[]).unwrap();
        prop_assert!(wrong_sides(&net, &pts).is_empty());
        if let Ok(out) = Localizer::default().localize(&net) {
            let bb = BiBoundary::new(&net);
            for i in 0..net.len() {
                if let Some(prov) = out.provenance(i).filter(|p| p.step > 1) {
                    prop_assert!(prov.matches_network(&net, &bb, i), "node {i}");
                    prop_assert!(prov.recheck().unwrap());
                }
            }
        }
    }
}

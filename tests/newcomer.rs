//! The newcomer's program of the crate docs, run as a test, and what it
//! prints: every node's line and the decided verdict.

use afala::{Criterion, Exact, LocalConfig, Localizer, Network, NodeStatus, Verdict};

fn pts() -> [[f64; 2]; 6] {
    [
        [0.0, 0.0],
        [20.0, 0.0],
        [9.0, 16.0],
        [11.0, -9.0],
        [25.0, 12.0],
        [-6.0, 14.0],
    ]
}

fn network() -> Result<Network, afala::Error> {
    let pts = pts();
    let d = |a: usize, b: usize| (pts[a][0] - pts[b][0]).hypot(pts[a][1] - pts[b][1]);
    let triples = (0..6)
        .flat_map(|a| (a + 1..6).map(move |b| (a, b)))
        .filter(|&(a, b)| d(a, b) <= 26.0)
        .map(|(a, b)| (a, b, d(a, b)));
    Ok(Network::from_distances(pts.len(), 0.1, triples)?)
}

#[test]
fn the_first_program_runs() -> Result<(), afala::Error> {
    let net = network()?;
    let loc = Localizer::default().localize(&net)?;
    let lines: Vec<String> = loc.nodes().map(|node| node.to_string()).collect();
    assert_eq!(lines.len(), 6);
    for (id, (line, node)) in lines.iter().zip(loc.nodes()).enumerate() {
        assert!(line.starts_with(&format!("node {id}")), "{line}");
        match node.status {
            NodeStatus::Initial => assert!(line.ends_with("initial triangle"), "{line}"),
            NodeStatus::Localized(p) => {
                assert!(line.contains(&format!("{} of q = ", p.verdict)), "{line}");
            }
            NodeStatus::Unlocalized(why) => assert!(line.ends_with(&format!("({why})"))),
        }
    }
    let cfg = LocalConfig::builder()
        .eps(0.2)
        .op(20.1)
        .oq(18.0)
        .pq(15.2)
        .oi(17.3)
        .pi(12.0)
        .range_lower(19.5)
        .build()?;
    let decision = Exact::default().decide(&cfg)?;
    assert_eq!(decision.verdict.to_string(), "opposite");
    assert_eq!(decision.verdict, Verdict::Opposite);
    assert!(Network::from_distances(3, 0.1, [(0, 1, f64::NAN)]).is_err());
    Ok(())
}

#[test]
fn default_is_the_documented_localizer() {
    let net = network().unwrap();
    let named = Localizer::with_criterion(
        Localizer::default_criterion(),
        afala::LocalizerOptions::default(),
    );
    assert_eq!(
        Localizer::default().localize(&net).unwrap(),
        named.localize(&net).unwrap()
    );
    // Its longest links are not all beyond 4/5 of the longest in an acute
    // triangle: the program runs on the fallback rule.
    let [special, random] = afala::InitialTriangle::DEFAULT_RULES;
    assert!(Localizer::default().localize_from(&net, special).is_err());
    assert_eq!(
        Localizer::default().localize(&net).unwrap(),
        Localizer::default().localize_from(&net, random).unwrap()
    );
}

#[test]
fn a_room_of_beacons_without_a_special_triangle_falls_back() {
    // Seven UWB beacons on the walls of a 10 × 6 room, every pair
    // measured: no triangle has all three edges beyond 4/5 of the
    // diagonal, so the paper's rule alone finds none.
    let pts = [
        [0.0, 0.0],
        [10.0, 0.0],
        [10.0, 6.0],
        [0.0, 6.0],
        [5.0, 0.0],
        [5.0, 6.0],
        [0.0, 3.0_f64],
    ];
    let d = |a: usize, b: usize| (pts[a][0] - pts[b][0]).hypot(pts[a][1] - pts[b][1]);
    let triples = (0..7).flat_map(|a| (a + 1..7).map(move |b| (a, b, d(a, b))));
    let net = Network::from_distances(7, 0.05, triples).unwrap();
    let loc = Localizer::default();
    assert_eq!(
        loc.localize_from(&net, afala::InitialTriangle::special(None)),
        Err(afala::MethodError::NoTriangle(
            afala::TriangleChoice::Special
        ))
    );
    let result = loc.localize(&net).unwrap();
    assert_eq!(
        result,
        loc.localize_from(&net, afala::InitialTriangle::random(0))
            .unwrap()
    );
    assert!(result.localized() >= 3);
}

//! The newcomer's first program (the crate docs of `afala` and the
//! README), in a user crate of its own with `default-features = false`:
//! `.ci/run` builds and runs it, so the facade's names stay as written.
//! Written as the docs show it (outside the workspace, so not formatted).

use afala::{Criterion, Exact, LocalConfig, Localizer, Network, Verdict};

fn main() -> Result<(), afala::Error> {
    let pts = [[0.0, 0.0], [20.0, 0.0], [9.0, 16.0], [11.0, -9.0], [25.0, 12.0], [-6.0, 14.0_f64]];
    let d = |a: usize, b: usize| (pts[a][0] - pts[b][0]).hypot(pts[a][1] - pts[b][1]);
    let triples = (0..6).flat_map(|a| (a + 1..6).map(move |b| (a, b)))
        .filter(|&(a, b)| d(a, b) <= 26.0).map(|(a, b)| (a, b, d(a, b)));
    let net = Network::from_distances(pts.len(), 0.1, triples)?;
    let loc = Localizer::default().localize(&net)?;
    for node in loc.nodes() {
        println!("{node}");
    }
    let cfg = LocalConfig::builder().eps(0.2).op(20.1).oq(18.0).pq(15.2).oi(17.3).pi(12.0)
        .range_lower(19.5).build()?;
    let decision = Exact::default().decide(&cfg)?;
    println!("{}", decision.verdict);
    assert_eq!(decision.verdict, Verdict::Opposite);
    assert!(Network::from_distances(3, 0.1, [(0, 1, f64::NAN)]).is_err());
    Ok(())
}

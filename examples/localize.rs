//! Build a network, localize it, and read the provenance of every node.
//!
//! `cargo run --example localize` (the built-in network), or
//! `cargo run --example localize -- examples/network.json` (a `NetworkSpec`
//! JSON file, the input format of `afala localize`).

use afala::core::bi_boundary::BiBoundary;
use afala::{Edge, InitialTriangle, Localizer, Network, NetworkSpec, NodeStatus};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let net = match std::env::args().nth(1) {
        Some(path) => {
            let spec: NetworkSpec = serde_json::from_str(&std::fs::read_to_string(&path)?)?;
            Network::from_spec(&spec)?
        }
        None => built_in()?,
    };

    // The bi-boundary model: bounds on each node's communication range.
    let bb = BiBoundary::new(&net);
    println!("node 0 range bounds: {:?}", bb.range(0));

    // Edges longer than 4/5 of the largest measured distance.
    let initial = InitialTriangle::special(None);
    let result = Localizer::default().localize_from(&net, initial)?;
    println!(
        "initial triangle {:?}; localized {} of {} nodes",
        result.initial,
        result.localized(),
        net.len()
    );
    for (i, status) in result.status.iter().enumerate() {
        match status {
            NodeStatus::Initial => {
                println!("{i:3}: {:?} initial triangle", result.estimates[i].unwrap())
            }
            NodeStatus::Localized(p) => {
                let [o, pp, q] = p.reference;
                println!(
                    "{i:3}: {:?} {} of q={q} across {o}-{pp} (theorem {:?}, step {}), re-checks: {}",
                    result.estimates[i].unwrap(),
                    p.verdict.as_str(),
                    p.theorem,
                    p.step,
                    p.recheck()? && p.matches_network(&net, &bb, i)
                );
            }
            NodeStatus::Unlocalized(reason) => println!("{i:3}: unlocalized ({})", reason.as_str()),
        }
    }
    Ok(())
}

/// A 5 × 4 grid with spacing 10, slightly perturbed, measured within 0.1.
fn built_in() -> Result<Network, Box<dyn std::error::Error>> {
    let mut pts = Vec::new();
    for r in 0..4 {
        for c in 0..5 {
            let jitter = ((r * 5 + c) as f64 * 1.7).sin() * 2.0;
            pts.push([10.0 * c as f64 + jitter, 10.0 * r as f64 - jitter]);
        }
    }
    let mut edges = Vec::new();
    for a in 0..pts.len() {
        for b in a + 1..pts.len() {
            let d = (pts[a][0] - pts[b][0]).hypot(pts[a][1] - pts[b][1]);
            if d <= 16.0 {
                let e = 0.1 * ((a * 31 + b * 17) as f64).cos(); // within ±0.1
                edges.push(Edge {
                    a,
                    b,
                    distance: d + e,
                });
            }
        }
    }
    Ok(Network::new(pts.len(), 0.1, &edges)?)
}

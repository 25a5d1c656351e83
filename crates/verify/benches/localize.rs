//! Localizing n = 200 nodes, r = 30, ε = 0.2 in the 100 × 100 square
//! (target: median ≤ 50 ms on one core).
//!
//! `cargo bench -p afala-verify --bench localize`

use std::hint::black_box;

use afala_core::localizer::{LocalizerOptions, Refinement};
use afala_core::methods::{InitialTriangle, TriangleChoice};
use afala_core::network::Network;
use afala_verify::netgen::{ErrorModel, NetParams};
use criterion::{Criterion, criterion_group, criterion_main};

/// Uniform nodes in 100 × 100, common radius `r`, errors uniform in ±ε
/// (afala-verify's generator).
fn network(n: usize, r: f64, eps: f64, seed: u64) -> Network {
    NetParams::in_square(n, 100.0, r, eps, ErrorModel::Uniform, seed)
        .generate()
        .expect("valid network")
        .network
}

fn bench(c: &mut Criterion) {
    let nets: Vec<Network> = (0..4).map(|s| network(200, 30.0, 0.2, s)).collect();
    let special = |seed| InitialTriangle::Choose {
        choice: TriangleChoice::Special,
        seed,
        range: Some(30.0),
    };
    let loc = afala_estimate::localizer(Default::default());
    for (k, net) in nets.iter().enumerate() {
        let r = loc.localize_from(net, special(k as u64)).expect("triangle");
        eprintln!(
            "network {k}: {} edges, localized {}/{}; {:?}",
            net.edge_count(),
            r.localized(),
            net.len(),
            r.stats
        );
    }
    let mut group = c.benchmark_group("localize");
    group.sample_size(30);
    group.bench_function("n200_r30_eps0.2", |b| {
        b.iter(|| black_box(loc.localize_from(black_box(&nets[0]), special(0)).unwrap()))
    });
    let plain = afala_estimate::localizer(LocalizerOptions {
        refinement: Refinement::None,
        ..LocalizerOptions::default()
    });
    group.bench_function("n200_r30_eps0.2_no_refine", |b| {
        b.iter(|| {
            black_box(
                plain
                    .localize_from(black_box(&nets[0]), special(0))
                    .unwrap(),
            )
        })
    });
    group.bench_function("n200_r30_eps0.2_four_networks", |b| {
        b.iter(|| {
            for (k, net) in nets.iter().enumerate() {
                black_box(loc.localize_from(net, special(k as u64)).unwrap());
            }
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

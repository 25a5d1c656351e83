//! One full side check (three regions, two bound pairs, verdict) at the
//! paper's scales, exact against the grid port on the same inputs; `exact`
//! is the default (coarse tolerance first), `exact-fine` the fine
//! tolerance alone.
//!
//! `cargo bench -p afala-core --bench check`; the `*-interval` entries run
//! the same layouts with every distance an asymmetric interval of width 2ε
//! (docs/performance.md compares them).

use afala_core::criterion::{Criterion, Exact, Grid};
use criterion::{BenchmarkId, Criterion as Bench, criterion_group, criterion_main};
use std::hint::black_box;

#[path = "support/configs.rs"]
mod support;
use support::{configs, interval_configs};

fn bench(c: &mut Bench) {
    let mut group = c.benchmark_group("check");
    for eps in [0.02, 0.2, 1.0, 3.0] {
        let inputs = configs(eps, 64, 42);
        let exact = Exact::default();
        let fine = Exact {
            coarse: None,
            ..exact
        };
        let grid = Grid;
        group.bench_with_input(BenchmarkId::new("exact", eps), &inputs, |b, inputs| {
            let mut k = 0;
            b.iter(|| {
                k = (k + 1) % inputs.len();
                black_box(exact.decide(black_box(&inputs[k])).ok())
            })
        });
        group.bench_with_input(BenchmarkId::new("exact-fine", eps), &inputs, |b, inputs| {
            let mut k = 0;
            b.iter(|| {
                k = (k + 1) % inputs.len();
                black_box(fine.decide(black_box(&inputs[k])).ok())
            })
        });
        group.bench_with_input(BenchmarkId::new("grid", eps), &inputs, |b, inputs| {
            let mut k = 0;
            b.iter(|| {
                k = (k + 1) % inputs.len();
                black_box(grid.decide(black_box(&inputs[k])).ok())
            })
        });
        let intervals = interval_configs(eps, 64, 42);
        group.bench_with_input(
            BenchmarkId::new("exact-interval", eps),
            &intervals,
            |b, inputs| {
                let mut k = 0;
                b.iter(|| {
                    k = (k + 1) % inputs.len();
                    black_box(exact.decide(black_box(&inputs[k])).ok())
                })
            },
        );
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

//! # afala-testkit
//!
//! The test oracles of afala, each written once: what a suite compares the
//! library against, kept apart from the library so that no published crate
//! carries them.
//!
//! * [`exact`]: the exact region `Ring ∩ SR ∩ H` of one local configuration
//!   as a membership predicate, and a sampler of its points, independent of
//!   the polygons.
//! * [`cases`]: property-test case counts, raised for long runs with
//!   `AFALA_VERIFY_CASES` (one variable for every suite).
//!
//! ```
//! use afala_geom::Side;
//! use afala_testkit::exact::ExactRegion;
//! use rand::SeedableRng;
//!
//! // q measured 18 from o and 15.2 from p, |op| = 20.1, all ± 0.2.
//! let rq = ExactRegion::new(0.2, 20.1, 18.0, 15.2, Side::Upper).expect("valid");
//! let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
//! let z = rq.sample(&mut rng).expect("the region is not empty");
//! assert!(rq.contains(z) && z[1] >= 0.0);
//! ```
//!
//! ## Where each oracle lives, and why the kit sits below afala-core
//!
//! The kit depends on afala-geom only. afala-core's tests and benches may
//! then use it without a cycle (a kit above core, used by core's tests,
//! would be a dev-dependency cycle, and its types would be those of another
//! compilation of core). The oracles that need a `Network` live above core,
//! once each:
//!
//! * networks with their truth: `afala_verify::netgen`; the localizer
//!   suites that need them (`localizer`, `intervals`, `grid`,
//!   `joint_criterion` and the `localize` bench, once afala-core's) are
//!   afala-verify's tests, so afala-core's tests use neither afala-verify
//!   nor afala-sim;
//! * the flip test: `afala_sim::flip` (the simulator's metrics count flips
//!   with it; afala-verify re-exports it);
//! * the exact regions of a `LocalConfig`: `afala_verify::exact::of_config`
//!   over this kit's [`exact::ExactRegion`];
//! * `dist` and the orientation sign: `afala_core::point`.
//!
//! afala-geom's own unit tests keep their crate-private support
//! (`testing.rs`, a brute-force grid over the same sets): they test
//! crate-private items, which no crate outside geom can reach, and a
//! dev-dependency of geom on this kit would be a cycle.
#![forbid(unsafe_code)]

pub mod cases;
pub mod exact;

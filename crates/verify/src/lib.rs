//! # afala-verify
//!
//! Tooling whose only job is to try to break the guarantee of docs/design.md §1:
//! *no node accepted by `afala` is ever flipped while every measurement
//! error is within ±ε*.
//!
//! * [`exact`]: the exact regions (Ring ∩ SR ∩ H) as membership predicates
//!   and a sampler of their points, independent of the polygons.
//! * [`witness`]: a search for a *real* configuration (one p on S, every
//!   distance within ±ε of its measurement, the q–i constraint satisfied)
//!   with i on the side a criterion excluded. Finding one refutes the
//!   verdict.
//! * [`netgen`]: bounded-error networks with their truth (pinned errors,
//!   near-collinear nodes, nodes at the edge of range, motion).
//! * [`judge`]: one localization of a true network judged against the
//!   promise (flips, verdicts, provenance), shared by the network suites.
//! * [`flip`]: the flip test of docs/design.md §1 with exact orientation signs.
//! * [`counterexample`]: configurations where the paper's sampled criterion
//!   (`Grid`) decides a side that a witness refutes.
//! * [`fault_harness`]: the fuzz harness of faulty inputs under a fault
//!   budget.
//! * [`trajectory_harness`]: moving swarms tracked epoch by epoch, every
//!   epoch judged (the trajectory suite and the epoch-stream fuzz target).
//! * [`cases`]: case counts, raised with `AFALA_VERIFY_CASES`.
//!
//! The tests are in `crates/verify/tests/`; see `docs/verification.md`.
#![forbid(unsafe_code)]

/// Case counts live in the test kit (one home for every suite).
pub use afala_testkit::cases;
pub mod counterexample;
pub mod exact;
pub mod fault_harness;
/// The flip test lives in `afala-sim` (its metrics count flips with it).
pub use afala_sim::flip;
pub mod harness;
pub mod joint_harness;
pub mod judge;
pub mod netgen;
pub mod patch_harness;
pub mod trajectory_harness;
pub mod witness;

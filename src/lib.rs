//! # afala
//!
//! Anchor-free localization of micro-UAV (or sensor) networks from noisy
//! pairwise distances that never flips a node while every measurement error
//! is within its bound (after Guo et al., IEEE TMC, with certified region
//! geometry instead of the paper's grid sampling).
//!
//! The everyday types are at the top level; the workspace crates stay
//! reachable as [`core`], [`geom`], (feature `estimate`, on by default)
//! `estimate` and (feature `sim`, on by default, implies `estimate`)
//! `sim`. Feature `plot` (on by default) adds the simulator's pictures. A
//! library user who only localizes turns the defaults off
//! (`default-features = false`) and compiles none of them: no sparse
//! algebra (faer) and no C library.
//!
//! ## Decisions, and the estimation after them
//!
//! [`Localizer`] is core's: it decides every side and places each node by
//! bilateration and a local refinement that keeps the side (the
//! [`Plain`](afala_core::localizer::Plain) estimator). The estimates the
//! CLI, the simulator and Python report also run the side-keeping global
//! solve and its search (the `Global` estimator of afala-estimate); with
//! feature `estimate`, `afala::estimate::localizer(options)` is that
//! localizer (`afala::estimate::Localizer`), and
//! `Localizer::default().with_estimator(afala::estimate::Global)` turns a
//! localizer into it. Either way the decisions are the same.
//!
//! ```
//! # #[cfg(feature = "estimate")] {
//! use afala::{Localizer, LocalizerOptions, Network};
//! let pts = [[0.0, 0.0], [20.0, 0.0], [9.0, 16.0], [11.0, -9.0], [25.0, 12.0]];
//! let net = Network::from_positions(&pts, 30.0, 0.05)?;
//! let plain = Localizer::default().localize(&net)?;
//! let global = afala::estimate::localizer(LocalizerOptions::default()).localize(&net)?;
//! assert!(plain.global.is_none() && global.global.is_some());
//! assert_eq!(plain.localized(), global.localized());
//! # }
//! # Ok::<(), afala::Error>(())
//! ```
//!
//! ## A first program
//!
//! Measured distances in, every node's certified side out, and one side
//! decided by hand (the README's program, with `afala = { …,
//! default-features = false }`):
//!
//! ```
//! use afala::{Criterion, Exact, LocalConfig, Localizer, Network, Verdict};
//!
//! fn main() -> Result<(), afala::Error> {
//!     let pts = [[0.0, 0.0], [20.0, 0.0], [9.0, 16.0], [11.0, -9.0], [25.0, 12.0], [-6.0, 14.0_f64]];
//!     let d = |a: usize, b: usize| (pts[a][0] - pts[b][0]).hypot(pts[a][1] - pts[b][1]);
//!     let triples = (0..6).flat_map(|a| (a + 1..6).map(move |b| (a, b)))
//!         .filter(|&(a, b)| d(a, b) <= 26.0).map(|(a, b)| (a, b, d(a, b)));
//!     let net = Network::from_distances(pts.len(), 0.1, triples)?;
//!     let loc = Localizer::default().localize(&net)?;
//!     for node in loc.nodes() {
//!         println!("{node}");
//!     }
//!     let cfg = LocalConfig::builder().eps(0.2).op(20.1).oq(18.0).pq(15.2).oi(17.3).pi(12.0)
//!         .range_lower(19.5).build()?;
//!     let decision = Exact::default().decide(&cfg)?;
//!     println!("{}", decision.verdict);
//!     assert_eq!(decision.verdict, Verdict::Opposite);
//!     assert!(Network::from_distances(3, 0.1, [(0, 1, f64::NAN)]).is_err());
//!     Ok(())
//! }
//! ```
//!
//! What it uses:
//!
//! * [`Network::from_distances`] validates the `(a, b, distance)` triples
//!   and the bound ε: a NaN, negative or absurdly large distance is an
//!   error naming the edge, never a wrong answer.
//! * [`Localizer::default`] is the certified [`Exact`] criterion
//!   ([`Localizer::default_criterion`]) with [`LocalizerOptions::default`];
//!   [`Localizer::localize`] starts from the paper's special triangle and
//!   falls back to a random one when there is none
//!   ([`InitialTriangle::DEFAULT_RULES`]); [`Localizer::localize_from`]
//!   takes the [`InitialTriangle`] you choose.
//! * Each node prints as `node 3 at (x, y): opposite of q = 2 across o–p =
//!   0–1, theorem 1` ([`NodeView`]): localized nodes are on the side the
//!   theorem certifies whenever every measurement is within ±ε. Its
//!   [`Provenance`] holds the configuration, which re-checks.
//! * [`LocalConfig::builder`] names the five distances o–p, o–q, p–q, o–i,
//!   p–i and what is known of q–i ([`qi`](LocalConfigBuilder::qi) when
//!   measured, Theorem 2; [`range_lower`](LocalConfigBuilder::range_lower)
//!   when q and i are not neighbours, Theorem 1); any distance may be an
//!   interval `[lo, hi]`. [`Criterion::decide`] gives the [`Verdict`]
//!   (`same`, `opposite`, `ambiguous`, `inconsistent`) with the certified
//!   bounds it was decided from; the [`check`] protocol answers such
//!   configurations as JSON lines.
//! * [`Error`] takes every library error, so `?` works throughout.
//!
//! Options live in [`LocalizerOptions`] ([`Refinement`], [`JointOptions`]
//! with [`JointMode`], [`GlobalOptions`]); the defaults are the ones the
//! goldens and docs/accuracy.md measure.
//!
//! ## Decide one side
//!
//! One local configuration: o, p fix a line, q is placed, i is to be
//! placed; five measured distances (readings ± ε or intervals), and what
//! is known of q–i:
//!
//! ```
//! use afala::{Criterion, Exact, LocalConfig, Verdict};
//! let cfg = LocalConfig::builder()
//!     .eps(0.2).op(20.1).oq(18.0).pq(15.2).oi([17.1, 17.5]).pi(12.0)
//!     .range_lower(19.5) // q and i are not neighbours: Theorem 1
//!     .build()?;
//! let decision = Exact::default().decide(&cfg)?;
//! assert_eq!(decision.verdict, Verdict::Opposite);
//! // The certified bounds it was decided from: q's side is too close for D_qi.
//! assert!(decision.same.unwrap().max < 19.5);
//! # Ok::<(), afala::Error>(())
//! ```
//!
//! ## Align estimates to known positions
//!
//! Anchor-free estimates are defined up to a rigid motion (reflection
//! included). With a few surveyed nodes, fit the motion and map every
//! estimate:
//!
//! ```
//! use afala::RigidMotion;
//! let estimates = [[0.0, 0.0], [10.0, 0.0], [4.0, 7.0], [6.0, -3.0]];
//! let surveyed = [[5.0, 5.0], [5.0, 15.0], [-2.0, 9.0]]; // nodes 0, 1, 2
//! let fit = RigidMotion::fit(&estimates[..3], &surveyed).expect("two or more pairs");
//! let node3 = fit.apply(estimates[3]);
//! assert!((node3[0] - 8.0).abs() < 1e-9 && (node3[1] - 11.0).abs() < 1e-9);
//! ```
#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub use afala_core as core;
#[cfg(feature = "estimate")]
pub use afala_estimate as estimate;
pub use afala_geom as geom;
#[cfg(feature = "sim")]
pub use afala_sim as sim;

mod error;

pub use error::Error;

pub use afala_core::check;
pub use afala_core::criterion::{Criterion, Exact, Grid};
pub use afala_core::localizer::{
    JointMode, JointOptions, Localization, LocalizeStats, Localizer, LocalizerOptions, NodeStatus,
    NodeView, Refinement, UnlocalizedReason,
};
pub use afala_core::methods::{Method, MethodKind};
pub use afala_core::network::{Edge, ErrorBound, Network, NetworkError, NetworkSpec, NodeId};
pub use afala_core::provenance::{Provenance, Theorem};
pub use afala_core::solve::options::GlobalOptions;
pub use afala_core::tracker::{Motion, TrackError, TrackUpdateError, Tracker};
pub use afala_core::{
    ConfigError, ConfigLine, Decision, InitialTriangle, LocalConfig, LocalConfigBuilder,
    Measurement, MeasurementError, MethodError, Outcome, Point, RigidMotion, ThirdConstraint,
    TriangleChoice, Verdict,
};
pub use afala_geom::{DistanceBounds, Tolerance};

/// The README's Rust examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

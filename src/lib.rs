//! # afala
//!
//! Anchor-free localization of micro-UAV (or sensor) networks from noisy
//! pairwise distances that never flips a node while every measurement error
//! is within its bound (after Guo et al., IEEE TMC, with certified region
//! geometry instead of the paper's grid sampling).
//!
//! The everyday types are at the top level; the workspace crates stay
//! reachable as [`core`], [`geom`] and (feature `sim`, on by default)
//! `sim`. Feature `plot` (on by default) adds the simulator's pictures. A
//! library user who only localizes turns the defaults off
//! (`default-features = false`) and compiles neither.
//!
//! ## Localize measured data
//!
//! Build a [`Network`] of measured distances, localize it, read why each node
//! is where it is:
//!
//! ```
//! use afala::{Edge, InitialTriangle, Localizer, Network, NodeStatus};
//!
//! // Measured distances (here: exact distances of a small layout), ε = 0.1.
//! let pts = [[0.0, 0.0], [20.0, 0.0], [9.0, 16.0], [11.0, -9.0], [25.0, 12.0], [-6.0, 14.0]];
//! let mut edges = Vec::new();
//! for a in 0..pts.len() {
//!     for b in a + 1..pts.len() {
//!         let d = afala::core::point::dist(pts[a], pts[b]);
//!         if d <= 26.0 {
//!             edges.push(Edge { a, b, distance: d });
//!         }
//!     }
//! }
//! let net = Network::new(pts.len(), 0.1, &edges)?;
//!
//! let result = Localizer::default().localize(&net, InitialTriangle::random(1))?;
//! println!("initial triangle {:?}, {} of {} localized", result.initial, result.localized(), net.len());
//! for node in result.nodes() {
//!     match node.status {
//!         NodeStatus::Localized(p) => {
//!             // Same/Opposite: the node relative to q across line o–p, certified.
//!             println!("{}: {:?} {:?} of {:?} (theorem {:?})", node.id, node.estimate, p.verdict, p.reference, p.theorem);
//!             assert!(p.recheck()?); // the stored configuration re-checks
//!         }
//!         NodeStatus::Initial => println!("{}: {:?} (initial triangle)", node.id, node.estimate),
//!         NodeStatus::Unlocalized(why) => println!("{}: unlocalized, {why:?}", node.id),
//!     }
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Decide one side
//!
//! One local configuration: o, p fix a line, q is placed, i is to be placed;
//! five measured distances, the bound ε, and what is known of q–i:
//!
//! ```
//! use afala::{ConfigLine, Criterion, Exact, LocalConfig, Verdict};
//! let cfg = LocalConfig::try_from(ConfigLine {
//!     eps: Some(0.2), op: 20.1.into(), oq: 18.0.into(), pq: 15.2.into(),
//!     oi: 17.3.into(), pi: 12.0.into(), // or any of them an interval: [lo, hi].into()
//!     qi: None, range_lower: Some(19.5), // q and i are not neighbours: Theorem 1
//! })?;
//! let decision = Exact::default().decide(&cfg)?;
//! assert_eq!(decision.verdict, Verdict::Opposite);
//! // The certified bounds it was decided from: q's side is too close for D_qi.
//! assert!(decision.same.unwrap().max < 19.5);
//! # Ok::<(), afala::ConfigError>(())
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
pub use afala_geom as geom;
#[cfg(feature = "sim")]
pub use afala_sim as sim;

pub use afala_core::criterion::{Criterion, Exact, Grid};
pub use afala_core::localizer::{
    Localization, LocalizeStats, Localizer, LocalizerOptions, NodeStatus, NodeView,
    UnlocalizedReason,
};
pub use afala_core::methods::{Method, MethodKind};
pub use afala_core::network::{Edge, ErrorBound, Network, NetworkError, NetworkSpec, NodeId};
pub use afala_core::provenance::{Provenance, Theorem};
pub use afala_core::{
    ConfigError, ConfigLine, Decision, InitialTriangle, LocalConfig, Measurement, MethodError,
    Outcome, Point, RigidMotion, ThirdConstraint, TriangleChoice, Verdict,
};
pub use afala_geom::{DistanceBounds, Tolerance};

/// The README's Rust examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

//! # afala-core
//!
//! Network localization without flip ambiguities: the network model, the
//! bi-boundary range model, the side-decision criteria (Theorems 1 and 2 of
//! Guo et al., decided with certified geometry from [`afala_geom`]), the
//! [`Localizer`](localizer::Localizer) and the baseline methods.
//!
//! ```
//! use afala_core::{criterion::{Criterion, Exact}, LocalConfig, ThirdConstraint};
//! let cfg = LocalConfig::new(0.2, 20.1, 18.0, 15.2, 17.3, 12.0, ThirdConstraint::qi(10.4))?;
//! let decision = Exact::default().decide(&cfg)?;
//! println!("{:?}", decision.verdict);
//! # Ok::<(), afala_core::ConfigError>(())
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod altitude;
pub mod batch;
pub mod bi_boundary;
pub mod bilateration;
pub mod check;
mod config;
mod config_builder;
pub mod criterion;
pub mod error_model;
pub mod estimate;
pub mod localizer;
mod measurement;
pub mod methods;
pub mod names;
pub mod network;
mod outcome;
pub mod point;
pub mod provenance;
pub mod report;
pub mod rigid;
pub mod settings;
pub mod solve;
pub mod tracker;
pub mod triangle;
mod verdict;

pub use config::{ConfigError, ConfigLine, LocalConfig, ThirdConstraint};
pub use config_builder::LocalConfigBuilder;
pub use measurement::{Measurement, MeasurementError};
pub use outcome::Outcome;
pub use point::Point;
pub use rigid::RigidMotion;
pub use triangle::{InitialTriangle, MethodError, TriangleChoice};
pub use verdict::{Decision, Verdict};

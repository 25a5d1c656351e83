//! # afala-sim
//!
//! The experiments of Guo et al. §V, reproducible from a seed: random
//! scenarios ([`scenario`]), the measurement and motion error models
//! ([`measurement`], [`motion`]), one seeded instance and one run of a method
//! on it ([`instance`]), the alignment of estimates to the truth
//! ([`align`]), the metrics ([`metrics`]), the paper's parameter sweeps
//! ([`sweep`]) and the figures (`plot`).
//!
//! Features: `plot` (default) builds the figures, module `plot` and
//! `sweep::plot`, with plotters in pure Rust (text from a bundled font,
//! no system library). Without it (`default-features = false`) the crate
//! simulates and writes CSV only, and plotters is not compiled.
//!
//! ```
//! use afala_sim::instance::{InstanceConfig, Instance};
//! use afala_sim::methods::MethodKind;
//! use afala_core::methods::TriangleChoice;
//! let cfg = InstanceConfig::new(60, 30.0, 0.2);
//! let inst = Instance::generate(&cfg, 7)?;
//! let run = inst.run(MethodKind::Tla, TriangleChoice::Random, 7)?;
//! assert!(run.metrics.localized >= 3);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub mod accuracy;
pub mod align;
pub mod faults;
pub mod flip;
pub mod instance;
pub mod measurement;
pub mod methods;
pub mod metrics;
pub mod motion;
#[cfg(feature = "plot")]
pub mod plot;
pub mod ranging;
pub mod scenario;
pub mod seed;
pub mod simulate;
pub mod sweep;
pub mod trajectory;
#[cfg(feature = "plot")]
pub mod trajectory_chart;

use thiserror::Error;

/// Why a simulation could not be set up or written.
#[derive(Debug, Error)]
pub enum SimError {
    /// A parameter is out of its domain.
    #[error("invalid parameter {name} = {value}: {why}")]
    BadParameter {
        /// The parameter.
        name: &'static str,
        /// Its value, as text.
        value: String,
        /// What is required.
        why: &'static str,
    },
    /// The generated network was rejected (should not happen).
    #[error("network: {0}")]
    Network(#[from] afala_core::network::NetworkError),
    /// The method could not run.
    #[error("method: {0}")]
    Method(#[from] afala_core::methods::MethodError),
    /// Drawing a figure failed (only raised with the `plot` feature; the
    /// variant stays without it, so the enum is the same either way).
    #[error("plot {path}: {message}")]
    Plot {
        /// The output file.
        path: String,
        /// The backend's message.
        message: String,
    },
    /// Writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The error.
        source: std::io::Error,
    },
}

pub(crate) fn bad(name: &'static str, value: impl ToString, why: &'static str) -> SimError {
    SimError::BadParameter {
        name,
        value: value.to_string(),
        why,
    }
}

//! [`Error`]: one error type for programs that use several parts of afala.

use afala_core::altitude::AltitudeError;
use afala_core::network::{BoundFormError, NetworkError, SpecBoundError};
use afala_core::tracker::{TrackError, TrackUpdateError};
use afala_core::{ConfigError, MeasurementError, MethodError};
use afala_geom::GeomError;

/// Any error of the afala libraries, so that a program can use `?` on all
/// of them and return `Result<_, afala::Error>`. Each variant wraps the
/// crate's own typed error and displays as it does.
///
/// ```
/// use afala::{Localizer, Network};
/// fn localized(triples: &[(usize, usize, f64)]) -> Result<usize, afala::Error> {
///     let net = Network::from_distances(3, 0.1, triples.iter().copied())?; // NetworkError
///     Ok(Localizer::default().localize(&net)?.localized()) // MethodError
/// }
/// assert_eq!(localized(&[(0, 1, 10.0), (1, 2, 9.0), (0, 2, 9.5)])?, 3);
/// let err = localized(&[(0, 1, f64::NAN)]).unwrap_err();
/// assert!(matches!(err, afala::Error::Network(_)));
/// assert!(err.to_string().starts_with("edge 0 (0, 1) has distance NaN"));
/// # Ok::<(), afala::Error>(())
/// ```
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A network was rejected.
    #[error(transparent)]
    Network(#[from] NetworkError),
    /// A localization method could not run.
    #[error(transparent)]
    Method(#[from] MethodError),
    /// A local configuration cannot be decided.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A measurement cannot be used.
    #[error(transparent)]
    Measurement(#[from] MeasurementError),
    /// An altitude or its bound is invalid.
    #[error(transparent)]
    Altitude(#[from] AltitudeError),
    /// A network's error bound was given twice, or half of it.
    #[error(transparent)]
    SpecBound(#[from] SpecBoundError),
    /// An edge's own bound mixes forms.
    #[error(transparent)]
    BoundForm(#[from] BoundFormError),
    /// An epoch of a tracked swarm cannot be fused.
    #[error(transparent)]
    Track(#[from] TrackError),
    /// An epoch of a tracked swarm cannot be fused or localized.
    #[error(transparent)]
    TrackUpdate(#[from] TrackUpdateError),
    /// The geometry rejected its input.
    #[error(transparent)]
    Geom(#[from] GeomError),
    /// A simulation could not be set up or written.
    #[cfg(feature = "sim")]
    #[error(transparent)]
    Sim(#[from] afala_sim::SimError),
    /// Sweep shards could not be run, read or merged.
    #[cfg(feature = "sim")]
    #[error(transparent)]
    Shard(#[from] afala_sim::sweep::shard::ShardError),
}

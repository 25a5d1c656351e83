//! [`LocalConfigBuilder`]: a [`LocalConfig`] with every field named.

use crate::config::{ConfigError, ConfigLine, LocalConfig};
use crate::measurement::Measurement;

/// Builds a [`LocalConfig`] field by field ([`LocalConfig::builder`]):
/// the five distances, `eps` (unless every distance is an interval) and
/// exactly one of `qi` (Theorem 2) and `range_lower` (Theorem 1). A
/// distance is a reading (a number, ± ε) or an interval (`[lo, hi]`).
///
/// ```
/// use afala_core::{ConfigError, LocalConfig, Measurement};
/// let cfg = LocalConfig::builder()
///     .eps(0.2).op(20.1).oq(18.0).pq(15.2).oi(17.3).pi([11.8, 12.2])
///     .range_lower(19.5)
///     .build()?;
/// assert_eq!(cfg.pi, Measurement::Interval([11.8, 12.2]));
/// // A missing distance is named.
/// let missing = LocalConfig::builder().eps(0.2).op(20.1).oq(18.0).pq(15.2).oi(17.3).qi(3.0).build();
/// assert_eq!(missing, Err(ConfigError::MissingField { field: "pi" }));
/// // So is a bad one, as by every constructor.
/// let bad = LocalConfig::builder().eps(0.2).op(20.1).oq(18.0).pq(-1.0).oi(17.3).pi(12.0).qi(3.0).build();
/// assert!(matches!(bad, Err(ConfigError::Negative { field: "pq", .. })));
/// # Ok::<(), ConfigError>(())
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[must_use = "a builder does nothing until `build` is called"]
pub struct LocalConfigBuilder {
    eps: Option<f64>,
    op: Option<Measurement>,
    oq: Option<Measurement>,
    pq: Option<Measurement>,
    oi: Option<Measurement>,
    pi: Option<Measurement>,
    qi: Option<Measurement>,
    range_lower: Option<f64>,
}

impl LocalConfig {
    /// A [`LocalConfigBuilder`] with no field set.
    pub fn builder() -> LocalConfigBuilder {
        LocalConfigBuilder::default()
    }
}

impl LocalConfigBuilder {
    /// The bound ε of the readings.
    pub fn eps(self, eps: f64) -> Self {
        Self {
            eps: Some(eps),
            ..self
        }
    }

    /// d_op: o to p (the reference line's base).
    pub fn op(self, d: impl Into<Measurement>) -> Self {
        Self {
            op: Some(d.into()),
            ..self
        }
    }

    /// d_oq.
    pub fn oq(self, d: impl Into<Measurement>) -> Self {
        Self {
            oq: Some(d.into()),
            ..self
        }
    }

    /// d_pq.
    pub fn pq(self, d: impl Into<Measurement>) -> Self {
        Self {
            pq: Some(d.into()),
            ..self
        }
    }

    /// d_oi.
    pub fn oi(self, d: impl Into<Measurement>) -> Self {
        Self {
            oi: Some(d.into()),
            ..self
        }
    }

    /// d_pi.
    pub fn pi(self, d: impl Into<Measurement>) -> Self {
        Self {
            pi: Some(d.into()),
            ..self
        }
    }

    /// d_qi: q and i are neighbours (Theorem 2).
    pub fn qi(self, d: impl Into<Measurement>) -> Self {
        Self {
            qi: Some(d.into()),
            ..self
        }
    }

    /// D_qi: q and i are not neighbours, so they are farther apart than
    /// this (Theorem 1).
    pub fn range_lower(self, d: f64) -> Self {
        Self {
            range_lower: Some(d),
            ..self
        }
    }

    /// The validated configuration.
    ///
    /// # Errors
    /// [`ConfigError::MissingField`] naming the first distance not set
    /// (in the order op, oq, pq, oi, pi), then every error
    /// [`LocalConfig::try_from`] a [`ConfigLine`] gives (no third
    /// constraint or both, a bad value named by its field, no `eps` for a
    /// reading).
    pub fn build(self) -> Result<LocalConfig, ConfigError> {
        let need = |m: Option<Measurement>, field| m.ok_or(ConfigError::MissingField { field });
        LocalConfig::try_from(ConfigLine {
            eps: self.eps,
            op: need(self.op, "op")?,
            oq: need(self.oq, "oq")?,
            pq: need(self.pq, "pq")?,
            oi: need(self.oi, "oi")?,
            pi: need(self.pi, "pi")?,
            qi: self.qi,
            range_lower: self.range_lower,
        })
    }
}

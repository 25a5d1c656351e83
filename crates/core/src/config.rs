//! [`LocalConfig`]: the measured inputs of one side decision.
//!
//! One decision involves four nodes: `o` and `p` fix the frame (o at the
//! origin, p on the positive x-axis), `q` is localized and adjacent to both,
//! and `i` is the node being placed. Every measured distance is within ±ε of
//! the truth; the decision is whether `i` lies on the same side of line o–p as
//! `q` or on the opposite side.

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// What is known about the pair q–i, which decides the theorem used.
///
/// On the wire it is the field `qi` or `range_lower` of a [`LocalConfig`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ThirdConstraint {
    /// q and i are neighbours and `d̂_qi` was measured: Theorem 2.
    #[serde(rename = "qi")]
    Measured(f64),
    /// q and i are *not* neighbours, so their true distance exceeds `D_qi`
    /// (the bi-boundary lower bound on their common range): Theorem 1.
    RangeLower(f64),
}

/// The measured distances and error bound of one local configuration.
///
/// Build it with [`LocalConfig::new`] or, naming every field, from a
/// [`ConfigLine`] (`LocalConfig::try_from`); both validate every value. The
/// fields stay public for reading.
///
/// Its serde form is the `afala check` input line, the same everywhere (check
/// lines, provenance in `afala localize` output, Python's `to_dict`), and
/// deserializing validates it:
///
/// ```
/// use afala_core::{ConfigLine, LocalConfig, ThirdConstraint};
/// let cfg = LocalConfig::new(0.2, 20.1, 18.0, 15.2, 17.3, 12.0, ThirdConstraint::Measured(10.4))?;
/// assert_eq!(cfg.op, 20.1);
/// let named = LocalConfig::try_from(ConfigLine {
///     eps: 0.2, op: 20.1, oq: 18.0, pq: 15.2, oi: 17.3, pi: 12.0,
///     qi: Some(10.4), range_lower: None,
/// })?;
/// assert_eq!(named, cfg);
/// let json = serde_json::to_string(&cfg).unwrap();
/// assert_eq!(json, r#"{"eps":0.2,"op":20.1,"oq":18.0,"pq":15.2,"oi":17.3,"pi":12.0,"qi":10.4}"#);
/// assert_eq!(serde_json::from_str::<LocalConfig>(&json).unwrap(), cfg);
/// assert!(serde_json::from_str::<LocalConfig>(&json.replace("0.2", "-0.2")).is_err());
/// # Ok::<(), afala_core::ConfigError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ConfigLine", into = "ConfigLine")]
pub struct LocalConfig {
    /// Bound ε ≥ 0 on |d − d̂| for every measured pair.
    pub eps: f64,
    /// Measured d̂_op.
    pub op: f64,
    /// Measured d̂_oq.
    pub oq: f64,
    /// Measured d̂_pq.
    pub pq: f64,
    /// Measured d̂_oi.
    pub oi: f64,
    /// Measured d̂_pi.
    pub pi: f64,
    /// d̂_qi (Theorem 2) or D_qi (Theorem 1).
    pub third: ThirdConstraint,
}

/// The wire form of a [`LocalConfig`]: the `afala check` input line.
/// Exactly one of `qi` (Theorem 2) and `range_lower` (D_qi, Theorem 1)
/// must be present; unknown fields are rejected so that a misspelt key is an
/// error rather than silently ignored.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConfigLine {
    /// Error bound ε.
    pub eps: f64,
    /// d̂_op.
    pub op: f64,
    /// d̂_oq.
    pub oq: f64,
    /// d̂_pq.
    pub pq: f64,
    /// d̂_oi.
    pub oi: f64,
    /// d̂_pi.
    pub pi: f64,
    /// d̂_qi, when q and i are neighbours.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub qi: Option<f64>,
    /// D_qi, when they are not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub range_lower: Option<f64>,
}

impl TryFrom<ConfigLine> for LocalConfig {
    type Error = ConfigError;

    fn try_from(l: ConfigLine) -> Result<Self, ConfigError> {
        let third = match (l.qi, l.range_lower) {
            (Some(qi), None) => ThirdConstraint::Measured(qi),
            (None, Some(d)) => ThirdConstraint::RangeLower(d),
            (Some(_), Some(_)) => return Err(ConfigError::BothThirdConstraints),
            (None, None) => return Err(ConfigError::MissingThirdConstraint),
        };
        LocalConfig::new(l.eps, l.op, l.oq, l.pq, l.oi, l.pi, third)
    }
}

impl From<LocalConfig> for ConfigLine {
    fn from(c: LocalConfig) -> Self {
        let (qi, range_lower) = match c.third {
            ThirdConstraint::Measured(d) => (Some(d), None),
            ThirdConstraint::RangeLower(d) => (None, Some(d)),
        };
        ConfigLine {
            eps: c.eps,
            op: c.op,
            oq: c.oq,
            pq: c.pq,
            oi: c.oi,
            pi: c.pi,
            qi,
            range_lower,
        }
    }
}

/// Why a [`LocalConfig`] cannot be decided.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ConfigError {
    /// Neither `qi` nor `range_lower` was given.
    #[error(
        "missing the third constraint: give \"qi\" (q and i are neighbours) or \"range_lower\" (they are not)"
    )]
    MissingThirdConstraint,
    /// Both `qi` and `range_lower` were given.
    #[error(
        "give exactly one of \"qi\" (q and i are neighbours) and \"range_lower\" (they are not), not both"
    )]
    BothThirdConstraints,
    /// A distance or ε is NaN or infinite.
    #[error("{field} must be a finite number, got {value}")]
    NotFinite {
        /// Name of the offending field.
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// A distance or ε is larger than [`LocalConfig::MAX_VALUE`].
    #[error(
        "{field} = {value} is too large: values above {max:e} would overflow the geometry's squared distances"
    )]
    TooLarge {
        /// Name of the offending field.
        field: &'static str,
        /// The value given.
        value: f64,
        /// The limit.
        max: f64,
    },
    /// A distance or ε is negative.
    #[error("{field} must not be negative, got {value}")]
    Negative {
        /// Name of the offending field.
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// `d̂_op − ε ≤ 0`: o and p may coincide, so they cannot fix a frame.
    #[error("op = {op} must exceed eps = {eps}: o and p may coincide and cannot fix a frame")]
    DegenerateBase {
        /// Measured d̂_op.
        op: f64,
        /// The error bound.
        eps: f64,
    },
    /// The geometry rejected a derived value (not expected after
    /// validation; reported rather than panicking).
    #[error("geometry: {0}")]
    Geometry(#[from] afala_geom::GeomError),
}

impl LocalConfig {
    /// Largest accepted distance or ε: the geometry's own limit,
    /// [`afala_geom::MAX_VALUE`] (10¹⁵⁰). The geometry squares distances and
    /// multiplies them by small factors; 10¹⁵⁰ keeps every intermediate
    /// far from f64 overflow (~1.8·10³⁰⁸) while no physical network comes
    /// near it.
    pub const MAX_VALUE: f64 = afala_geom::MAX_VALUE;

    /// Validates and builds a configuration.
    ///
    /// # Errors
    /// [`ConfigError`] when any value is NaN, infinite or negative, or when
    /// `op ≤ eps`.
    pub fn new(
        eps: f64,
        op: f64,
        oq: f64,
        pq: f64,
        oi: f64,
        pi: f64,
        third: ThirdConstraint,
    ) -> Result<Self, ConfigError> {
        let cfg = Self {
            eps,
            op,
            oq,
            pq,
            oi,
            pi,
            third,
        };
        cfg.validate()?;
        Ok(cfg)
    }

    /// Checks the invariants [`LocalConfig::new`] establishes; useful after
    /// deserializing or editing the public fields.
    ///
    /// # Errors
    /// See [`LocalConfig::new`].
    pub fn validate(&self) -> Result<(), ConfigError> {
        let (third_name, third_value) = match self.third {
            ThirdConstraint::Measured(v) => ("qi", v),
            ThirdConstraint::RangeLower(v) => ("range_lower", v),
        };
        for (field, value) in [
            ("eps", self.eps),
            ("op", self.op),
            ("oq", self.oq),
            ("pq", self.pq),
            ("oi", self.oi),
            ("pi", self.pi),
            (third_name, third_value),
        ] {
            if !value.is_finite() {
                return Err(ConfigError::NotFinite { field, value });
            }
            if value < 0.0 {
                return Err(ConfigError::Negative { field, value });
            }
            if value > Self::MAX_VALUE {
                return Err(ConfigError::TooLarge {
                    field,
                    value,
                    max: Self::MAX_VALUE,
                });
            }
        }
        if self.op - self.eps <= 0.0 {
            return Err(ConfigError::DegenerateBase {
                op: self.op,
                eps: self.eps,
            });
        }
        Ok(())
    }

    /// The largest distance in the configuration: the length scale that
    /// rounding margins are relative to.
    pub fn scale(&self) -> f64 {
        let third = match self.third {
            ThirdConstraint::Measured(v) | ThirdConstraint::RangeLower(v) => v,
        };
        [self.op, self.oq, self.pq, self.oi, self.pi, third]
            .into_iter()
            .fold(self.eps, f64::max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ok() -> LocalConfig {
        LocalConfig::new(
            0.2,
            20.1,
            18.0,
            15.2,
            17.3,
            12.0,
            ThirdConstraint::Measured(10.4),
        )
        .unwrap()
    }

    #[test]
    fn rejects_each_bad_value() {
        let base = ok();
        let mut c = base;
        c.eps = f64::NAN;
        assert!(matches!(
            c.validate(),
            Err(ConfigError::NotFinite { field: "eps", .. })
        ));
        let mut c = base;
        c.pq = -1.0;
        assert!(matches!(
            c.validate(),
            Err(ConfigError::Negative { field: "pq", .. })
        ));
        let mut c = base;
        c.third = ThirdConstraint::RangeLower(f64::INFINITY);
        assert!(matches!(
            c.validate(),
            Err(ConfigError::NotFinite {
                field: "range_lower",
                ..
            })
        ));
        let mut c = base;
        c.op = 0.2;
        assert!(matches!(
            c.validate(),
            Err(ConfigError::DegenerateBase { .. })
        ));
        let mut c = base;
        c.oi = 1e200;
        assert!(matches!(
            c.validate(),
            Err(ConfigError::TooLarge { field: "oi", .. })
        ));
        let mut c = base;
        c.eps = 0.0;
        assert!(c.validate().is_ok(), "eps = 0 is a valid bound");
    }
}

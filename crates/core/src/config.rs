//! [`LocalConfig`]: the measured inputs of one side decision.
//!
//! One decision involves four nodes: `o` and `p` fix the frame (o at the
//! origin, p on the positive x-axis), `q` is localized and adjacent to both,
//! and `i` is the node being placed. Every measured distance is a
//! [`Measurement`]: a reading within ±ε of the truth, or an interval that
//! holds it; the decision is whether `i` lies on the same side of line o–p
//! as `q` or on the opposite side.

use afala_geom::{Band, ShortFloat};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::measurement::{Measurement, MeasurementError, check_value};

/// What is known about the pair q–i, which decides the theorem used.
///
/// On the wire it is the field `qi` or `range_lower` of a [`LocalConfig`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ThirdConstraint {
    /// q and i are neighbours and d_qi was measured (a reading or an
    /// interval): Theorem 2.
    #[serde(rename = "qi")]
    Measured(Measurement),
    /// q and i are *not* neighbours, so their true distance exceeds `D_qi`
    /// (the bi-boundary lower bound on their common range): Theorem 1.
    RangeLower(f64),
}

/// The measured distances and error bound of one local configuration.
///
/// Build it with [`LocalConfig::builder`] (every field named),
/// [`LocalConfig::new`] (every distance a reading ± ε),
/// [`LocalConfig::from_measurements`] (any mix of readings and intervals)
/// or, naming every field, from a [`ConfigLine`] (`LocalConfig::try_from`);
/// all validate every value. The fields stay public for reading.
///
/// Its serde form is the `afala check` input line, the same everywhere (check
/// lines, provenance in `afala localize` output, Python's `to_dict`), and
/// deserializing validates it:
///
/// ```
/// use afala_core::{ConfigLine, LocalConfig, Measurement, ThirdConstraint};
/// let cfg = LocalConfig::new(0.2, 20.1, 18.0, 15.2, 17.3, 12.0, ThirdConstraint::qi(10.4))?;
/// assert_eq!(cfg.op, Measurement::Reading(20.1));
/// let named = LocalConfig::try_from(ConfigLine {
///     eps: Some(0.2), op: 20.1.into(), oq: 18.0.into(), pq: 15.2.into(),
///     oi: 17.3.into(), pi: 12.0.into(), qi: Some(10.4.into()), range_lower: None,
/// })?;
/// assert_eq!(named, cfg);
/// let json = serde_json::to_string(&cfg).unwrap();
/// assert_eq!(json, r#"{"eps":0.2,"op":20.1,"oq":18.0,"pq":15.2,"oi":17.3,"pi":12.0,"qi":10.4}"#);
/// assert_eq!(serde_json::from_str::<LocalConfig>(&json).unwrap(), cfg);
/// assert!(serde_json::from_str::<LocalConfig>(&json.replace("0.2", "-0.2")).is_err());
/// // Any distance may be an interval; eps may go when all of them are.
/// let iv = r#"{"op":[19.9,20.3],"oq":[17.8,18.9],"pq":15.2,"oi":17.3,"pi":12.0,"qi":[10.0,10.4]}"#;
/// assert!(serde_json::from_str::<LocalConfig>(iv).is_err()); // pq, oi, pi need eps
/// let with_eps = iv.replace("{", r#"{"eps":0.2,"#);
/// let mixed: LocalConfig = serde_json::from_str(&with_eps).unwrap();
/// assert_eq!(mixed.oq, Measurement::Interval([17.8, 18.9]));
/// assert_eq!(serde_json::to_string(&mixed).unwrap(), with_eps);
/// # Ok::<(), afala_core::ConfigError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ConfigLine", into = "ConfigLine")]
pub struct LocalConfig {
    /// Bound ε ≥ 0 on |d − d̂| for every distance given as a reading;
    /// `None` only when every distance is an interval.
    pub eps: Option<f64>,
    /// d_op: o to p.
    pub op: Measurement,
    /// d_oq.
    pub oq: Measurement,
    /// d_pq.
    pub pq: Measurement,
    /// d_oi.
    pub oi: Measurement,
    /// d_pi.
    pub pi: Measurement,
    /// d_qi (Theorem 2) or D_qi (Theorem 1).
    pub third: ThirdConstraint,
}

/// The wire form of a [`LocalConfig`]: the `afala check` input line.
/// Each distance is a number (a reading, ± `eps`) or `[lo, hi]`
/// ([`Measurement`]); `eps` may be left out when every distance is an
/// interval. Exactly one of `qi` (Theorem 2) and `range_lower` (D_qi,
/// Theorem 1) must be present; unknown fields are rejected so that a
/// misspelt key is an error rather than silently ignored.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConfigLine {
    /// Error bound ε of the readings.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub eps: Option<f64>,
    /// d_op.
    pub op: Measurement,
    /// d_oq.
    pub oq: Measurement,
    /// d_pq.
    pub pq: Measurement,
    /// d_oi.
    pub oi: Measurement,
    /// d_pi.
    pub pi: Measurement,
    /// d_qi, when q and i are neighbours.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub qi: Option<Measurement>,
    /// D_qi, when they are not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub range_lower: Option<f64>,
}

impl TryFrom<ConfigLine> for LocalConfig {
    type Error = ConfigError;

    fn try_from(l: ConfigLine) -> Result<Self, ConfigError> {
        let third = match (l.qi, l.range_lower) {
            (Some(qi), None) => ThirdConstraint::qi(qi),
            (None, Some(d)) => ThirdConstraint::RangeLower(d),
            (Some(_), Some(_)) => return Err(ConfigError::BothThirdConstraints),
            (None, None) => return Err(ConfigError::MissingThirdConstraint),
        };
        LocalConfig::from_measurements(l.eps, [l.op, l.oq, l.pq, l.oi, l.pi], third)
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
    /// A distance was not given to the [`LocalConfigBuilder`](crate::LocalConfigBuilder).
    #[error("missing {field}: every one of op, oq, pq, oi and pi is needed")]
    MissingField {
        /// Name of the missing field.
        field: &'static str,
    },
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
        "{field} = {} is too large: values above {max:e} would overflow the geometry's squared distances",
        ShortFloat(*.value)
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
    #[error("{field} must not be negative, got {}", ShortFloat(*.value))]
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
    /// An interval for d_op that reaches 0: o and p may coincide.
    #[error(
        "op's lower end must be positive, got {lo}: o and p may coincide and cannot fix a frame"
    )]
    DegenerateBaseInterval {
        /// The interval's lower end.
        lo: f64,
    },
    /// An interval whose lower end exceeds its upper end.
    #[error("{field} = [{lo}, {hi}]: the lower end exceeds the upper end")]
    Reversed {
        /// Name of the offending field.
        field: &'static str,
        /// Lower end given.
        lo: f64,
        /// Upper end given.
        hi: f64,
    },
    /// A distance given as a reading with no `eps` to go with it.
    #[error(
        "{field} is a reading but no eps was given: give \"eps\" or {field} as an interval [lo, hi]"
    )]
    MissingEps {
        /// Name of the offending field.
        field: &'static str,
    },
    /// A measurement of one of the joint test's neighbours w is invalid
    /// ([`crate::criterion::Joint`]).
    #[error("joint neighbour {index}: {field} {error}")]
    Neighbor {
        /// The neighbour's index in the list given.
        index: usize,
        /// Its field: `ow`, `pw`, `qw` or `wi`.
        field: &'static str,
        /// What is wrong with it.
        error: MeasurementError,
    },
    /// A measurement of a member of the propagation test's patch is
    /// invalid ([`crate::criterion::Propagation`]).
    #[error("patch member {index}: {field} {error}")]
    PatchMeasurement {
        /// The member's index in the patch's nodes.
        index: usize,
        /// Its field: `o`, `p` or `reach` (of link `index`).
        field: &'static str,
        /// What is wrong with it.
        error: MeasurementError,
    },
    /// A patch member measured to neither o nor p: no region to start from.
    #[error(
        "patch member {index} is linked to neither o nor p: give at least one of its distances"
    )]
    PatchMemberUnplaced {
        /// The member's index in the patch's nodes.
        index: usize,
    },
    /// A patch link that does not join two different members.
    #[error(
        "patch link {index} joins {a} and {b}: a link joins two different members among 0..{members} (0 = q, 1 = i, 2.. the nodes), and q–i is the configuration's own"
    )]
    PatchLink {
        /// The link's index.
        index: usize,
        /// Its ends.
        a: usize,
        /// Its ends.
        b: usize,
        /// How many members the patch has.
        members: usize,
    },
    /// The geometry rejected a derived value (not expected after
    /// validation; reported rather than panicking).
    #[error("geometry: {0}")]
    Geometry(#[from] afala_geom::GeomError),
}

impl ThirdConstraint {
    /// Theorem 2's constraint from a reading or an interval of d_qi.
    ///
    /// ```
    /// use afala_core::{Measurement, ThirdConstraint};
    /// assert_eq!(ThirdConstraint::qi(10.4), ThirdConstraint::Measured(Measurement::Reading(10.4)));
    /// assert_eq!(ThirdConstraint::qi([10.0, 10.5]), ThirdConstraint::Measured(Measurement::Interval([10.0, 10.5])));
    /// ```
    pub fn qi(d: impl Into<Measurement>) -> Self {
        ThirdConstraint::Measured(d.into())
    }
}

impl From<MeasurementError> for ConfigError {
    /// Only for errors without a field to name (never expected: every
    /// measurement is validated by name first).
    fn from(e: MeasurementError) -> Self {
        ConfigError::named("distance", e)
    }
}

impl ConfigError {
    /// A [`MeasurementError`] of the field `field`.
    fn named(field: &'static str, e: MeasurementError) -> Self {
        match e {
            MeasurementError::NotFinite(value) => ConfigError::NotFinite { field, value },
            MeasurementError::Negative(value) => ConfigError::Negative { field, value },
            MeasurementError::TooLarge(value) => ConfigError::TooLarge {
                field,
                value,
                max: LocalConfig::MAX_VALUE,
            },
            MeasurementError::Reversed { lo, hi } => ConfigError::Reversed { field, lo, hi },
            MeasurementError::MissingEps => ConfigError::MissingEps { field },
        }
    }
}

impl LocalConfig {
    /// Largest accepted distance or ε: the geometry's own limit,
    /// [`afala_geom::MAX_VALUE`] (10¹⁵⁰). The geometry squares distances and
    /// multiplies them by small factors; 10¹⁵⁰ keeps every intermediate
    /// far from f64 overflow (~1.8·10³⁰⁸) while no physical network comes
    /// near it.
    pub const MAX_VALUE: f64 = afala_geom::MAX_VALUE;

    /// Validates and builds a configuration whose distances are all
    /// readings within ±`eps` (and `third`'s, if measured, as it says).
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
        Self::from_measurements(
            Some(eps),
            [op, oq, pq, oi, pi].map(Measurement::from),
            third,
        )
    }

    /// Validates and builds a configuration from the measurements of d_op,
    /// d_oq, d_pq, d_oi, d_pi (in that order), each a reading (± `eps`) or
    /// an interval.
    ///
    /// ```
    /// use afala_core::{LocalConfig, Measurement, ThirdConstraint, ConfigError};
    /// use Measurement::{Interval, Reading};
    /// // An NLOS link o–i: it may read long by up to 1.5, never short.
    /// let cfg = LocalConfig::from_measurements(
    ///     Some(0.2),
    ///     [Reading(20.1), Reading(18.0), Reading(15.2), Interval([17.3 - 1.7, 17.5]), Reading(12.0)],
    ///     ThirdConstraint::qi(23.4),
    /// )?;
    /// assert_eq!(cfg.band(cfg.oi)?.inner(), 17.3 - 1.7);
    /// let bad = LocalConfig::from_measurements(None, [Reading(20.1); 5], ThirdConstraint::qi(1.0));
    /// assert!(matches!(bad, Err(ConfigError::MissingEps { field: "op" })));
    /// # Ok::<(), ConfigError>(())
    /// ```
    ///
    /// # Errors
    /// [`ConfigError`] naming the field: a value NaN, infinite, negative or
    /// too large, an interval with lo > hi, a reading without `eps`, or a
    /// d_op that may be 0.
    pub fn from_measurements(
        eps: Option<f64>,
        [op, oq, pq, oi, pi]: [Measurement; 5],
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
    /// See [`LocalConfig::from_measurements`].
    pub fn validate(&self) -> Result<(), ConfigError> {
        if let Some(eps) = self.eps {
            check_value(eps).map_err(|e| ConfigError::named("eps", e))?;
        }
        let third = match self.third {
            ThirdConstraint::Measured(m) => ("qi", m),
            ThirdConstraint::RangeLower(v) => ("range_lower", Measurement::Reading(v)),
        };
        for (field, m) in self.named().into_iter().chain([third]) {
            m.validate().map_err(|e| ConfigError::named(field, e))?;
        }
        for (field, m) in self.named().into_iter().chain([third]) {
            // D_qi is a bound, not a reading: it needs no ε.
            if m.is_reading() && self.eps.is_none() && field != "range_lower" {
                return Err(ConfigError::MissingEps { field });
            }
        }
        let base = self.band(self.op)?;
        if base.inner() <= 0.0 {
            return Err(match (self.op, self.eps) {
                (Measurement::Reading(op), Some(eps)) => ConfigError::DegenerateBase { op, eps },
                _ => ConfigError::DegenerateBaseInterval { lo: base.inner() },
            });
        }
        Ok(())
    }

    /// The five measurements by field name.
    fn named(&self) -> [(&'static str, Measurement); 5] {
        [
            ("op", self.op),
            ("oq", self.oq),
            ("pq", self.pq),
            ("oi", self.oi),
            ("pi", self.pi),
        ]
    }

    /// The distances `m` (one of this configuration's measurements) allows:
    /// a reading ± [`LocalConfig::eps`], or the interval.
    ///
    /// # Errors
    /// [`ConfigError`] when `m` is invalid or a reading and `eps` is `None`.
    pub fn band(&self, m: Measurement) -> Result<Band, ConfigError> {
        Ok(m.band(self.eps)?)
    }

    /// The interval of Theorem 2 (`None` for Theorem 1).
    ///
    /// # Errors
    /// See [`LocalConfig::band`].
    pub fn qi_band(&self) -> Result<Option<Band>, ConfigError> {
        match self.third {
            ThirdConstraint::Measured(m) => self.band(m).map(Some),
            ThirdConstraint::RangeLower(_) => Ok(None),
        }
    }

    /// The error scale of the configuration: the largest half-width of its
    /// bands (ε when every distance is a reading).
    ///
    /// # Errors
    /// See [`LocalConfig::band`].
    pub fn resolution(&self) -> Result<f64, ConfigError> {
        let mut widest = 0.0f64;
        for (_, m) in self.named() {
            widest = widest.max(self.band(m)?.half_width());
        }
        if let Some(b) = self.qi_band()? {
            widest = widest.max(b.half_width());
        }
        Ok(widest)
    }

    /// The largest distance in the configuration: the length scale that
    /// rounding margins are relative to.
    pub fn scale(&self) -> f64 {
        let third = match self.third {
            ThirdConstraint::Measured(m) => m.largest(),
            ThirdConstraint::RangeLower(v) => v,
        };
        self.named()
            .into_iter()
            .map(|(_, m)| m.largest())
            .chain([third])
            .fold(self.eps.unwrap_or(0.0), f64::max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ok() -> LocalConfig {
        LocalConfig::new(0.2, 20.1, 18.0, 15.2, 17.3, 12.0, ThirdConstraint::qi(10.4)).unwrap()
    }

    #[test]
    fn rejects_each_bad_value() {
        let base = ok();
        let mut c = base;
        c.eps = Some(f64::NAN);
        assert!(matches!(
            c.validate(),
            Err(ConfigError::NotFinite { field: "eps", .. })
        ));
        let mut c = base;
        c.pq = (-1.0).into();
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
        c.op = 0.2.into();
        assert!(matches!(
            c.validate(),
            Err(ConfigError::DegenerateBase { .. })
        ));
        let mut c = base;
        c.oi = 1e200.into();
        assert!(matches!(
            c.validate(),
            Err(ConfigError::TooLarge { field: "oi", .. })
        ));
        let mut c = base;
        c.eps = Some(0.0);
        assert!(c.validate().is_ok(), "eps = 0 is a valid bound");
    }

    #[test]
    fn rejects_bad_intervals_by_name() {
        let base = ok();
        let mut c = base;
        c.oq = [18.5, 18.0].into();
        assert!(matches!(
            c.validate(),
            Err(ConfigError::Reversed { field: "oq", .. })
        ));
        let mut c = base;
        c.third = ThirdConstraint::qi([-0.5, 3.0]);
        assert!(matches!(
            c.validate(),
            Err(ConfigError::Negative { field: "qi", .. })
        ));
        let mut c = base;
        c.pi = [11.0, f64::INFINITY].into();
        assert!(matches!(
            c.validate(),
            Err(ConfigError::NotFinite { field: "pi", .. })
        ));
        let mut c = base;
        c.op = [0.0, 20.0].into();
        assert!(matches!(
            c.validate(),
            Err(ConfigError::DegenerateBaseInterval { .. })
        ));
        let mut c = base;
        c.eps = None;
        assert!(matches!(
            c.validate(),
            Err(ConfigError::MissingEps { field: "op" })
        ));
        let all = LocalConfig::from_measurements(
            None,
            [
                [20.0, 20.2],
                [18.0, 18.0],
                [15.0, 15.4],
                [17.0, 17.6],
                [11.9, 12.0],
            ]
            .map(Measurement::from),
            ThirdConstraint::RangeLower(9.0),
        );
        assert!(all.is_ok(), "no eps needed: every distance is an interval");
    }

    #[test]
    fn a_reading_and_its_interval_have_one_band() {
        let c = ok();
        let as_interval = |m: Measurement| {
            let d = m.estimate();
            Measurement::from([d - 0.2, d + 0.2])
        };
        let iv = LocalConfig {
            op: as_interval(c.op),
            ..c
        };
        let (a, b) = (c.band(c.op).unwrap(), iv.band(iv.op).unwrap());
        assert_eq!((a.inner(), a.outer()), (b.inner(), b.outer()));
    }
}

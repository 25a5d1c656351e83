//! The exact regions of one local configuration, as predicates: the test
//! kit's [`ExactRegion`], and the three regions of a [`LocalConfig`] (which
//! the kit cannot build: it sits below afala-core).

use afala_core::{LocalConfig, Measurement};
use afala_geom::{Ring, Side, SweptRing};
pub use afala_testkit::exact::ExactRegion;

/// R_q, R_i^same, R_i^opp of a configuration, from its bands (so readings
/// and intervals alike). `None` when a value is invalid.
///
/// ```
/// use afala_core::{LocalConfig, ThirdConstraint};
/// use afala_geom::Side;
/// use afala_verify::exact::of_config;
///
/// let third = ThirdConstraint::RangeLower(19.5);
/// let cfg = LocalConfig::new(0.2, 20.1, 18.0, 15.2, 17.3, 12.0, third)?;
/// let [rq, same, opp] = of_config(&cfg).expect("valid");
/// assert_eq!((rq.side, same.side, opp.side), (Side::Upper, Side::Upper, Side::Lower));
/// // The opposite region lies below line o–p.
/// assert!(!opp.contains([10.0, 5.0]));
/// # Ok::<(), afala_core::ConfigError>(())
/// ```
pub fn of_config(cfg: &LocalConfig) -> Option<[ExactRegion; 3]> {
    let region = |d_o: Measurement, d_p: Measurement, side| {
        Some(ExactRegion {
            ring: Ring::with_band([0.0, 0.0], cfg.band(d_o).ok()?).ok()?,
            swept: SweptRing::over(cfg.band(cfg.op).ok()?, cfg.band(d_p).ok()?),
            side,
        })
    };
    Some([
        region(cfg.oq, cfg.pq, Side::Upper)?,
        region(cfg.oi, cfg.pi, Side::Upper)?,
        region(cfg.oi, cfg.pi, Side::Lower)?,
    ])
}

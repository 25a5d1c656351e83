//! The fault flags `afala simulate` and `afala sweep` share: link loss,
//! outliers and the reading of absent pairs (docs/faults.md). At their
//! defaults the simulator keeps the paper's model and the outputs are
//! unchanged.

use afala_core::network::AbsentReading;
use afala_sim::faults::{FaultModel, OutlierSign};

/// Fault model and absent reading of a simulation.
#[derive(Debug, Clone, clap::Args)]
pub struct FaultArgs {
    /// Fraction of in-range links never measured (link loss), in [0, 1].
    #[arg(long, value_name = "F", default_value_t = 0.0)]
    pub link_loss: f64,
    /// Fraction of measured readings replaced by outliers beyond their
    /// bound, in [0, 1].
    #[arg(long, value_name = "F", default_value_t = 0.0)]
    pub outliers: f64,
    /// Which way outliers go: long, short or both.
    #[arg(long, value_name = "long|short|both", default_value = "long", value_parser = parse_sign)]
    pub outlier_sign: OutlierSign,
    /// An outlier's deviation from the true distance, uniform in [LO, HI].
    #[arg(long, value_name = "LO,HI", default_value = "3,10", value_parser = parse_magnitude)]
    pub outlier_magnitude: [f64; 2],
    /// How the method reads pairs that were not measured: `out_of_range`
    /// (the paper's link model) or `unknown` (they may be within range).
    #[arg(long, value_name = "out_of_range|unknown", default_value = "out_of_range", value_parser = parse_absent)]
    pub absent: AbsentReading,
}

impl FaultArgs {
    /// The fault model the flags give.
    pub fn model(&self) -> FaultModel {
        FaultModel {
            link_loss: self.link_loss,
            outliers: self.outliers,
            outlier_sign: self.outlier_sign,
            outlier_magnitude: self.outlier_magnitude,
        }
    }
}

fn parse_sign(s: &str) -> Result<OutlierSign, String> {
    s.parse().map_err(|e: afala_sim::SimError| e.to_string())
}

/// `out_of_range` or `unknown` (also for `afala localize --absent`).
pub fn parse_absent(s: &str) -> Result<AbsentReading, String> {
    s.parse()
        .map_err(|e: afala_core::names::UnknownName| e.to_string())
}

fn parse_magnitude(s: &str) -> Result<[f64; 2], String> {
    let parts: Vec<&str> = s.split(',').collect();
    let [lo, hi] = parts[..] else {
        return Err(format!("{s:?}: expected LO,HI"));
    };
    let num = |v: &str| v.trim().parse::<f64>().map_err(|e| format!("{v:?}: {e}"));
    Ok([num(lo)?, num(hi)?])
}

//! [`Verdict`] and [`Decision`]: the outcome of one side decision.

use std::fmt;

use afala_geom::DistanceBounds;
use serde::{Deserialize, Serialize};

/// Where `i` lies relative to `q` across line o–p.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    /// The same-side region is excluded: `i` is on the other side from `q`.
    Opposite,
    /// The opposite-side region is excluded: `i` is on `q`'s side.
    Same,
    /// Neither side is excluded: placing `i` from this reference could flip it.
    Ambiguous,
    /// Both sides, or q's own region, are excluded: the measurements
    /// contradict ε, so nothing may be localized from them.
    Inconsistent,
}

impl Verdict {
    /// True for the two verdicts that decide a side.
    pub fn is_decided(self) -> bool {
        matches!(self, Verdict::Opposite | Verdict::Same)
    }

    /// The lowercase name used on the command line and in JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            Verdict::Opposite => "opposite",
            Verdict::Same => "same",
            Verdict::Ambiguous => "ambiguous",
            Verdict::Inconsistent => "inconsistent",
        }
    }

    /// Combines the two per-side exclusions into a verdict (docs/design.md §1).
    pub fn from_exclusions(same_excluded: bool, opposite_excluded: bool) -> Self {
        match (same_excluded, opposite_excluded) {
            (true, false) => Verdict::Opposite,
            (false, true) => Verdict::Same,
            (false, false) => Verdict::Ambiguous,
            (true, true) => Verdict::Inconsistent,
        }
    }
}

impl fmt::Display for Verdict {
    /// The check protocol's name ([`Verdict::as_str`]).
    ///
    /// ```
    /// use afala_core::Verdict;
    /// assert_eq!(Verdict::Opposite.to_string(), "opposite");
    /// assert_eq!(format!("{:>9}", Verdict::Same), "     same");
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(self.as_str())
    }
}

/// A verdict with the distance bounds it was decided from.
///
/// `same` bounds the distances between R_q and R_i on q's side, `opposite`
/// those between R_q and R_i on the other side; `None` means that region is
/// empty.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Decision {
    /// The verdict.
    pub verdict: Verdict,
    /// Bounds between R_q and R_i^same, `None` when either is empty.
    pub same: Option<DistanceBounds>,
    /// Bounds between R_q and R_i^opp, `None` when either is empty.
    pub opposite: Option<DistanceBounds>,
}

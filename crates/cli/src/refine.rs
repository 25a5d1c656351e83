//! `--refine global|local|none`, shared by `simulate`, `localize` and
//! `sweep`, and `--joint off|kept|every`, shared by `localize` and `sweep`.

use afala_core::localizer::{JointMode, Refinement};

/// `--joint`'s value ([`JointMode`]'s names; a bare `--joint` is `every`).
pub fn parse_joint(s: &str) -> Result<JointMode, String> {
    s.parse()
}

/// `--refine` values ([`Refinement`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum RefineArg {
    /// Per-node refinement, polishing, then the joint side-keeping
    /// least-squares solve of all rigidly determined nodes.
    #[default]
    Global,
    /// Per-node refinement and polishing only (the estimates before the
    /// global solve existed).
    Local,
    /// Bilateration only.
    None,
}

impl RefineArg {
    /// The library's mode.
    pub fn mode(self) -> Refinement {
        match self {
            RefineArg::Global => Refinement::Global,
            RefineArg::Local => Refinement::Local,
            RefineArg::None => Refinement::None,
        }
    }
}

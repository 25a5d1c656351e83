//! `--refine global|local|none`, and `--joint off|kept|every` with
//! `--no-patch` ([`JointArgs`]), shared by `simulate`, `localize` and
//! `sweep`.

use afala_core::localizer::{JointMode, JointOptions, Refinement};

/// `--joint` and `--no-patch`: where `afala`'s joint criterion runs and
/// whether its runs use the patch.
#[derive(Debug, Clone, Copy, clap::Args)]
pub struct JointArgs {
    /// Where the joint criterion runs after the single checks leave a
    /// node ambiguous: `kept` (default: the run kept among the initial
    /// triangles, once more), `every` (every run; a bare `--joint`) or
    /// `off`. Its decisions carry theorem 3 and the neighbour used
    /// (docs/coverage.md "Joint criterion").
    #[arg(long, value_name = "MODE", default_value = JointOptions::default().mode.as_str(),
          default_missing_value = JointMode::Every.as_str(),
          num_args = 0..=1, require_equals = true, value_parser = parse_joint)]
    pub joint: JointMode,
    /// Do not decide the nodes still waiting when the search runs dry
    /// through the patch around them (theorem 4, docs/coverage.md "The
    /// patch"; on by default wherever the joint criterion runs).
    #[arg(long)]
    pub no_patch: bool,
}

impl JointArgs {
    /// Whether the patch is on.
    pub fn patch(self) -> bool {
        !self.no_patch
    }
}

/// `--joint`'s value ([`JointMode`]'s names; a bare `--joint` is `every`).
fn parse_joint(s: &str) -> Result<JointMode, String> {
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

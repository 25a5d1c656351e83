//! [`AfalaSettings`]: the settings of the `afala` method a user chooses
//! (on the command line, in Python, in a sweep or a simulation), as
//! opposed to the tuning knobs of [`LocalizerOptions`].

use serde::{Deserialize, Serialize};

use crate::localizer::{JointMode, JointOptions, LocalizerOptions, Refinement};

/// The user-facing settings of the `afala` method: what `afala simulate`,
/// `localize` and `sweep` take as flags, what `afala.simulate`,
/// `afala.localize` and `afala.sweep_shard` take as keywords, and what the
/// reports record in `params`. Everything else the localizer reads is
/// tuning ([`LocalizerOptions`]), fixed at its defaults for users;
/// [`AfalaSettings::apply`] is the one place that turns these settings
/// into options.
///
/// Named for the method rather than "localizer options": the baselines
/// (`tla`, `sela`, …) ignore them, so a front end stores them beside the
/// method's name and passes them on only to `afala`.
///
/// Serde: the reports flatten it into `params`, so `refine` and
/// `initial_triangles` always appear and `joint` and `patch` only when not
/// their defaults; every field may be left out when read back. With core's
/// `clap` feature it is a `clap::Args`, flattened into every command.
///
/// ```
/// use afala_core::localizer::{JointMode, LocalizerOptions, Refinement};
/// use afala_core::settings::AfalaSettings;
///
/// let settings = AfalaSettings { refine: Refinement::Local, joint: JointMode::Off,
///                                ..AfalaSettings::default() };
/// let options = LocalizerOptions::from(settings);
/// assert_eq!(options.refinement, Refinement::Local);
/// assert_eq!(options.joint.mode, JointMode::Off);
/// assert_eq!(serde_json::to_string(&settings)?,
///            r#"{"refine":"local","initial_triangles":8,"joint":"off"}"#);
/// # Ok::<(), serde_json::Error>(())
/// ```
///
/// # Adding a setting
/// A new user-facing setting (a fault budget, a reading of absent pairs)
/// is one field here, and nowhere else in the library or the CLI:
/// 1. the field, with its default in `Default` and its serde attributes
///    (`skip_serializing_if` its default, so the existing reports keep
///    their bytes);
/// 2. its flag, in the field's `#[cfg_attr(feature = "clap", arg(…))]`
///    (every command that flattens these settings gains it);
/// 3. one line in [`AfalaSettings::apply`];
/// 4. its keyword in the Python package's settings parser
///    (`crates/python/src/options.rs`), and in the signatures of the
///    functions that take it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
#[serde(default)]
pub struct AfalaSettings {
    /// Estimation after the certified decisions (default
    /// [`Refinement::Global`]). Read as `refinement` too, the name sweep
    /// partial files used before.
    #[serde(alias = "refinement")]
    #[cfg_attr(
        feature = "clap",
        arg(long, value_enum, default_value_t = Refinement::default(),
            help = "`afala`'s estimation after the certified decisions: `global` (joint \
                    side-keeping least squares, the default), `local` (per-node refinement \
                    and polishing only) or `none` (bilateration only)")
    )]
    pub refine: Refinement,
    /// Initial triangles tried, at most
    /// ([`LocalizerOptions::initial_triangles`]; default 8, 1 is the
    /// paper's single triangle, front ends refuse 0).
    #[cfg_attr(
        feature = "clap",
        arg(long, value_name = "N",
            default_value_t = LocalizerOptions::default().initial_triangles,
            value_parser = clap::builder::TypedValueParser::map(
                clap::value_parser!(u64).range(1..),
                |k| usize::try_from(k).unwrap_or(usize::MAX)),
            help = "Initial triangles `afala` tries, at most, when a run from the rule's \
                    triangle leaves nodes unlocalized: each further one among nodes no run \
                    localized; the run localizing the most is kept if its dilution is within \
                    the limit (1: the paper's single triangle; docs/coverage.md)")
    )]
    pub initial_triangles: usize,
    /// On which runs the joint criterion decides where the single checks
    /// leave a node ambiguous ([`JointOptions::mode`]; default
    /// [`JointMode::Kept`]).
    #[serde(skip_serializing_if = "is_default_joint")]
    #[cfg_attr(
        feature = "clap",
        arg(long, value_name = "MODE", default_value_t = JointOptions::default().mode,
            default_missing_value = JointMode::Every.as_str(),
            num_args = 0..=1, require_equals = true,
            value_parser = |s: &str| s.parse::<JointMode>(),
            help = "Where the joint criterion runs after the single checks leave a node \
                    ambiguous: `kept` (default: the run kept among the initial triangles, \
                    once more), `every` (every run; a bare `--joint`) or `off`. Its decisions \
                    carry theorem 3 and the neighbour used (docs/coverage.md \"Joint \
                    criterion\")")
    )]
    pub joint: JointMode,
    /// Whether the nodes still waiting when the search runs dry are
    /// decided through the patch around them ([`JointOptions::patch`];
    /// default true; the flag is `--no-patch`).
    #[serde(skip_serializing_if = "is_default_patch")]
    #[cfg_attr(
        feature = "clap",
        arg(long = "no-patch", action = clap::ArgAction::SetFalse,
            help = "Do not decide the nodes still waiting when the search runs dry through \
                    the patch around them (theorem 4, docs/coverage.md \"The patch\"; on by \
                    default wherever the joint criterion runs)")
    )]
    pub patch: bool,
    /// The fault budget K ([`LocalizerOptions::faults`]; default 0): a
    /// node is accepted only if its side stays certified when any K of the
    /// readings its decision rests on are wrong.
    #[serde(skip_serializing_if = "is_no_budget")]
    #[cfg_attr(
        feature = "clap",
        arg(long, value_name = "K", default_value_t = 0, allow_negative_numbers = true,
            value_parser = clap::builder::TypedValueParser::map(
                clap::value_parser!(i64).range(0..=i64::from(u32::MAX)),
                |k| u32::try_from(k).unwrap_or(u32::MAX)),
            help = "Fault budget: accept a node only if its side stays certified when any K \
                    of the readings its decision rests on are beyond their bound (0, the \
                    default: every reading within its bound; docs/faults.md)")
    )]
    pub faults: u32,
}

fn is_no_budget(k: &u32) -> bool {
    *k == 0
}

fn is_default_joint(mode: &JointMode) -> bool {
    *mode == JointOptions::default().mode
}

fn is_default_patch(patch: &bool) -> bool {
    *patch == JointOptions::default().patch
}

impl Default for AfalaSettings {
    /// The settings [`LocalizerOptions::default`] holds.
    fn default() -> Self {
        let options = LocalizerOptions::default();
        Self {
            refine: options.refinement,
            initial_triangles: options.initial_triangles,
            joint: options.joint.mode,
            patch: options.joint.patch,
            faults: options.faults,
        }
    }
}

impl AfalaSettings {
    /// Sets the options these settings choose, leaving the tuning as it
    /// is.
    ///
    /// ```
    /// use afala_core::localizer::{LocalizerOptions, Refinement};
    /// use afala_core::settings::AfalaSettings;
    ///
    /// let mut options = LocalizerOptions { polish_passes: 3, ..LocalizerOptions::default() };
    /// AfalaSettings { refine: Refinement::None, ..AfalaSettings::default() }.apply(&mut options);
    /// assert_eq!((options.refinement, options.polish_passes), (Refinement::None, 3));
    /// ```
    pub fn apply(&self, options: &mut LocalizerOptions) {
        options.refinement = self.refine;
        options.initial_triangles = self.initial_triangles;
        options.joint.mode = self.joint;
        options.joint.patch = self.patch;
        options.faults = self.faults;
    }
}

impl From<AfalaSettings> for LocalizerOptions {
    /// The default tuning with `settings` applied.
    fn from(settings: AfalaSettings) -> Self {
        let mut options = LocalizerOptions::default();
        settings.apply(&mut options);
        options
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_localizer_defaults() {
        assert_eq!(
            LocalizerOptions::from(AfalaSettings::default()),
            LocalizerOptions::default()
        );
    }

    #[test]
    fn serde_round_trips_and_skips_defaults() {
        let default = AfalaSettings::default();
        let json = serde_json::to_string(&default).unwrap();
        assert_eq!(json, r#"{"refine":"global","initial_triangles":8}"#);
        assert_eq!(
            serde_json::from_str::<AfalaSettings>(&json).unwrap(),
            default
        );
        let all = AfalaSettings {
            refine: Refinement::None,
            initial_triangles: 1,
            joint: JointMode::Every,
            patch: false,
            faults: 2,
        };
        let json = serde_json::to_string(&all).unwrap();
        assert_eq!(
            json,
            r#"{"refine":"none","initial_triangles":1,"joint":"every","patch":false,"faults":2}"#
        );
        let negative = serde_json::from_str::<AfalaSettings>(r#"{"faults":-1}"#);
        assert!(negative.unwrap_err().to_string().contains("invalid value"));
        assert_eq!(serde_json::from_str::<AfalaSettings>(&json).unwrap(), all);
        let old: AfalaSettings = serde_json::from_str(r#"{"refinement":"local"}"#).unwrap();
        assert_eq!(old.refine, Refinement::Local);
        assert_eq!(
            serde_json::from_str::<AfalaSettings>("{}").unwrap(),
            default
        );
    }

    #[test]
    fn flattened_fields_keep_their_place() {
        #[derive(Serialize, Deserialize, PartialEq, Debug)]
        struct Params {
            method: String,
            #[serde(flatten)]
            afala: AfalaSettings,
            seed: u64,
        }
        let p = Params {
            method: "afala".into(),
            afala: AfalaSettings::default(),
            seed: 7,
        };
        let json = serde_json::to_string(&p).unwrap();
        assert_eq!(
            json,
            r#"{"method":"afala","refine":"global","initial_triangles":8,"seed":7}"#
        );
        assert_eq!(serde_json::from_str::<Params>(&json).unwrap(), p);
    }

    #[test]
    fn by_name_enums_agree_with_serde() {
        for r in Refinement::ALL {
            assert_eq!(r.as_str().parse::<Refinement>(), Ok(r));
            assert_eq!(
                serde_json::to_string(&r).unwrap(),
                format!("{:?}", r.as_str())
            );
        }
        for j in JointMode::ALL {
            assert_eq!(j.as_str().parse::<JointMode>(), Ok(j));
            assert_eq!(
                serde_json::to_string(&j).unwrap(),
                format!("{:?}", j.as_str())
            );
        }
        let err = "full".parse::<Refinement>().unwrap_err();
        assert_eq!(
            err.to_string(),
            r#"refine "full": expected global, local or none"#
        );
    }

    #[cfg(feature = "clap")]
    mod cli {
        use clap::{Parser, ValueEnum};

        use super::*;

        #[derive(Debug, Parser)]
        struct Cmd {
            #[command(flatten)]
            afala: AfalaSettings,
        }

        fn parse(args: &[&str]) -> Result<AfalaSettings, clap::Error> {
            let argv = std::iter::once("cmd").chain(args.iter().copied());
            Cmd::try_parse_from(argv).map(|c| c.afala)
        }

        #[test]
        fn no_flags_are_the_defaults() {
            assert_eq!(parse(&[]).unwrap(), AfalaSettings::default());
        }

        #[test]
        fn every_flag_sets_its_field() {
            let s = parse(&[
                "--refine",
                "local",
                "--initial-triangles",
                "3",
                "--joint=off",
                "--no-patch",
                "--faults",
                "2",
            ])
            .unwrap();
            let expected = AfalaSettings {
                refine: Refinement::Local,
                initial_triangles: 3,
                joint: JointMode::Off,
                patch: false,
                faults: 2,
            };
            assert_eq!(s, expected);
            assert_eq!(parse(&["--joint"]).unwrap().joint, JointMode::Every);
        }

        #[test]
        fn bad_values_are_refused_with_the_names() {
            let err = parse(&["--joint=all"]).unwrap_err().to_string();
            assert!(err.contains("expected off, kept or every"), "{err}");
            let err = parse(&["--initial-triangles", "0"])
                .unwrap_err()
                .to_string();
            assert!(err.contains("--initial-triangles"), "{err}");
            assert!(parse(&["--refine", "full"]).is_err());
            let err = parse(&["--faults", "-1"]).unwrap_err().to_string();
            assert!(err.contains("--faults") && err.contains("-1"), "{err}");
        }

        #[test]
        fn clap_names_are_the_by_name_names() {
            for r in Refinement::ALL {
                assert_eq!(r.to_possible_value().unwrap().get_name(), r.as_str());
            }
            for t in crate::TriangleChoice::ALL {
                assert_eq!(t.to_possible_value().unwrap().get_name(), t.as_str());
            }
            for m in crate::methods::MethodKind::ALL {
                assert_eq!(m.to_possible_value().unwrap().get_name(), m.as_str());
            }
        }
    }
}

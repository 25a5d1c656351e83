//! Enums chosen by name on the command line, in Python and in JSON
//! ([`TriangleChoice`](crate::TriangleChoice),
//! [`MethodKind`](crate::methods::MethodKind),
//! [`JointMode`](crate::localizer::JointMode),
//! [`Refinement`](crate::localizer::Refinement)): one declaration of the
//! names gives `ALL`, `as_str`, `Display` and `FromStr`, whose error is an
//! [`UnknownName`] in one style, `joint mode "x": expected off, kept or
//! every`.
//!
//! ```
//! use afala_core::localizer::JointMode;
//! use afala_core::names::UnknownName;
//!
//! assert_eq!("every".parse::<JointMode>(), Ok(JointMode::Every));
//! assert_eq!(JointMode::Kept.to_string(), "kept");
//! let err: UnknownName = "all".parse::<JointMode>().unwrap_err();
//! assert_eq!(err.to_string(), r#"joint mode "all": expected off, kept or every"#);
//! ```

/// A name that is none of an enum's names.
///
/// ```
/// use afala_core::TriangleChoice;
/// let err = "acute".parse::<TriangleChoice>().unwrap_err();
/// assert_eq!(err.given, "acute");
/// assert_eq!(err.to_string(), r#"triangle rule "acute": expected special or random"#);
/// ```
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{what} {given:?}: expected {}", or_list(.expected))]
pub struct UnknownName {
    /// What was being named ("joint mode").
    pub what: &'static str,
    /// The name as given.
    pub given: String,
    /// The names accepted, in order.
    pub expected: &'static [&'static str],
}

/// `a`, `a or b`, `a, b or c`.
fn or_list(names: &[&str]) -> String {
    match names.split_last() {
        None => String::new(),
        Some((last, [])) => (*last).to_owned(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
    }
}

/// Declares the names of an enum's variants: `by_name!(Enum, "what", {
/// Variant => "name", … })` implements `Enum::ALL` (in the order given),
/// `Enum::as_str`, `Display` and `FromStr` (error [`UnknownName`]).
/// Serde and clap spell the same names through their own attributes; each
/// enum's tests check that they agree.
macro_rules! by_name {
    ($ty:ident, $what:literal, { $($variant:ident => $name:literal),+ $(,)? }) => {
        impl $ty {
            /// Every variant, in the order the names are listed.
            pub const ALL: [$ty; [$($name),+].len()] = [$($ty::$variant),+];

            /// The variant's name on the command line, in Python and in
            /// JSON.
            pub fn as_str(self) -> &'static str {
                match self {
                    $($ty::$variant => $name,)+
                }
            }
        }

        impl ::std::fmt::Display for $ty {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.write_str(self.as_str())
            }
        }

        impl ::std::str::FromStr for $ty {
            type Err = $crate::names::UnknownName;

            fn from_str(s: &str) -> Result<Self, Self::Err> {
                match s {
                    $($name => Ok($ty::$variant),)+
                    _ => Err($crate::names::UnknownName {
                        what: $what,
                        given: s.to_owned(),
                        expected: &[$($name),+],
                    }),
                }
            }
        }
    };
}

pub(crate) use by_name;

#[cfg(test)]
mod tests {
    use super::UnknownName;

    #[test]
    fn lists_one_two_and_three_names() {
        let err = |expected| UnknownName {
            what: "x",
            given: "y".into(),
            expected,
        };
        assert_eq!(err(&["a"]).to_string(), r#"x "y": expected a"#);
        assert_eq!(err(&["a", "b"]).to_string(), r#"x "y": expected a or b"#);
        assert_eq!(
            err(&["a", "b", "c"]).to_string(),
            r#"x "y": expected a, b or c"#
        );
    }
}

//! Case counts for the property tests.
//!
//! Every property test takes its case count from [`cases`]: the test's
//! default, or `AFALA_VERIFY_CASES` when that is set (the same number for
//! every test; `PROPTEST_CASES` is not consulted because each test sets its
//! own count explicitly).

/// The case count: `AFALA_VERIFY_CASES` when set to a positive integer,
/// else `default`.
///
/// ```
/// // Unset in a plain test run: the suite's own default.
/// if std::env::var_os("AFALA_VERIFY_CASES").is_none() {
///     assert_eq!(afala_testkit::cases::cases(400), 400);
/// }
/// ```
pub fn cases(default: u32) -> u32 {
    std::env::var("AFALA_VERIFY_CASES")
        .ok()
        .and_then(|v| v.trim().parse::<u32>().ok())
        .filter(|&n| n > 0)
        .unwrap_or(default)
}

/// A smaller count for the expensive tests: `AFALA_VERIFY_CASES / div`
/// (at least 1) when set, else `default`.
///
/// ```
/// if std::env::var_os("AFALA_VERIFY_CASES").is_none() {
///     assert_eq!(afala_testkit::cases::cases_div(24, 10), 24);
/// }
/// ```
pub fn cases_div(default: u32, div: u32) -> u32 {
    match std::env::var("AFALA_VERIFY_CASES")
        .ok()
        .and_then(|v| v.trim().parse::<u32>().ok())
    {
        Some(n) if n > 0 => (n / div.max(1)).max(1),
        _ => default,
    }
}

//! Fuzz target `check_line`: see `crates/verify/src/harness.rs` (`harness::check_line`)
//! for the properties checked. The same harness runs the committed corpus
//! in `cargo test -p afala-verify --test fuzz_corpus`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    afala_verify::harness::check_line(data);
});

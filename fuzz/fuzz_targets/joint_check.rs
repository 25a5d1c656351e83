//! Fuzz target `joint_check`: see `crates/verify/src/joint_harness.rs`
//! for the properties checked. The same harness runs the committed corpus
//! in `cargo test -p afala-verify --test fuzz_corpus`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    afala_verify::joint_harness::joint_check(data);
});

//! Fuzz target `patch_check`: see `crates/verify/src/patch_harness.rs`
//! for the properties checked. The same harness runs the committed corpus
//! in `cargo test -p afala-verify --test fuzz_corpus`.
#![no_main]

#[path = "../../crates/verify/src/harness.rs"]
#[allow(dead_code)]
mod harness;
#[path = "../../crates/verify/src/joint_harness.rs"]
#[allow(dead_code)]
mod joint_harness;
#[path = "../../crates/verify/src/patch_harness.rs"]
#[allow(dead_code)]
mod patch_harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    patch_harness::patch_check(data);
});

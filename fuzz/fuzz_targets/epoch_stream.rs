//! Fuzz target `epoch_stream`: see `crates/verify/src/trajectory_harness.rs`
//! for the properties checked. The same harness runs the committed corpus
//! in `cargo test -p afala-verify --test fuzz_corpus`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    afala_verify::trajectory_harness::epoch_stream(data);
});

//! Fuzz target `region_bounds`: see `crates/verify/src/harness.rs` (`harness::region_bounds`)
//! for the properties checked. The same harness runs the committed corpus
//! in `cargo test -p afala-verify --test fuzz_corpus`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    afala_verify::harness::region_bounds(data);
});

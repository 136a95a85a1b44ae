//! Fuzz target: `cnrrt_fuzz::checks::plan_small_grid` (what it checks is documented there).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| cnrrt_fuzz::checks::plan_small_grid(bytes));

//! Fuzz target: `cnrrt_fuzz::checks::parse_ros_yaml` (what it checks is documented there).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| cnrrt_fuzz::checks::parse_ros_yaml(bytes));

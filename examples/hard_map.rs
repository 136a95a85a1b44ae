//! The main demonstration: a hard fixture map, the five planners of the paper, ten seeds.
//!
//! `cargo run --release --example hard_map [paper|practical]` (practical by default) prints length, time, smoothness and success
//! (mean ± std, like the paper's Table 3) and writes each planner's path as SVG and PNG to
//! `target/pictures/hard_map/`.
mod common;
use std::process::ExitCode;

fn main() -> ExitCode {
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/pictures/hard_map");
    match common::fixture("hard/map1.png").and_then(|(map, q)| {
        common::compare("hard/map1.png", &map, &q, 10, common::profile_arg(1)?, &out)
    }) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

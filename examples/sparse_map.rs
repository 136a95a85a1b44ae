//! The five planners on a sparse fixture map, ten seeds each.
//!
//! `cargo run --release --example sparse_map`; pictures in `target/pictures/sparse_map/`.
mod common;
use std::process::ExitCode;

fn main() -> ExitCode {
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/pictures/sparse_map");
    match common::fixture("sparse/map1.png").and_then(|(map, q)| {
        common::compare(
            "sparse/map1.png",
            &map,
            &q,
            10,
            common::profile_arg(1)?,
            &out,
        )
    }) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

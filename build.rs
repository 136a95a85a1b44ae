//! Does nothing. It exists so that the facade's `[build-dependencies]` give the host-side
//! `syn` the features the whole workspace uses (Cargo.toml, docs/decisions.md): then
//! `cargo run --release --example hard_map` and `cargo test --workspace --release` share one
//! build of the proc macros and everything built on them.
fn main() {}

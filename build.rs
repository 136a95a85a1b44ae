//! Does nothing. It exists so that the facade's `[build-dependencies]` give the host-side
//! `syn` the features the whole workspace uses (Cargo.toml, docs/decisions.md): then
//! `cargo run --release --example hard_map` and `cargo test --workspace --release` share one
//! build of the proc macros and everything built on them.
fn main() {
    // Without this, Cargo reruns a build script whenever any file of the package changes, and
    // this package is the repository root: a regenerated table or a new model would rebuild
    // the facade and everything above it.
    println!("cargo::rerun-if-changed=build.rs");
}

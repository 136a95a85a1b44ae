//! The README's programs are the example files, byte for byte, so what a newcomer copies is
//! what the build compiles: `examples/quickstart.rs` against the facade and
//! `crates/cnrrt-core/examples/own_world.rs` against `cnrrt-core` alone.
use std::path::Path;

fn read(p: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(p)).unwrap()
}

#[test]
fn the_readme_shows_the_examples_verbatim() {
    let readme = read("README.md");
    for file in [
        "examples/quickstart.rs",
        "crates/cnrrt-core/examples/own_world.rs",
    ] {
        let code = read(file);
        assert!(
            readme.contains(&code),
            "README.md must contain {file} verbatim"
        );
    }
}

#[test]
fn the_readme_names_the_dependency_lines() {
    let readme = read("README.md");
    assert!(readme.contains(r#"cnrrt-core = { path = "../cnrrt/crates/cnrrt-core" }"#));
    assert!(readme.contains(r#"cnrrt = { path = "../cnrrt" }"#));
}

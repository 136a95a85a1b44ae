//! Replays the fuzz targets' committed inputs on stable Rust: the seeds (`fuzz/seeds/`) and
//! every input a fuzzer ever broke the code with (`fuzz/regressions/`), through the very
//! checks the targets run (`fuzz/src/checks.rs`). See docs/fuzzing.md.
#![allow(dead_code)]
#[path = "../fuzz/src/checks.rs"]
mod checks;

use std::path::Path;

fn inputs(target: &str) -> Vec<(String, Vec<u8>)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz");
    let mut out = Vec::new();
    for folder in ["seeds", "regressions"] {
        let Ok(entries) = std::fs::read_dir(root.join(folder).join(target)) else {
            continue;
        };
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            if name.starts_with('.') {
                continue;
            }
            out.push((
                format!("{folder}/{target}/{name}"),
                std::fs::read(e.path()).unwrap(),
            ));
        }
    }
    out.sort();
    out
}

#[test]
fn every_committed_fuzz_input_passes_its_target_s_checks() {
    type Check = fn(&[u8]);
    let targets: [(&str, Check); 5] = [
        ("parse_image", checks::parse_image),
        ("parse_movingai_map", checks::parse_movingai_map),
        ("parse_scen", checks::parse_scen),
        ("parse_ros_yaml", checks::parse_ros_yaml),
        ("plan_small_grid", checks::plan_small_grid),
    ];
    let mut replayed = 0;
    for (target, check) in targets {
        let files = inputs(target);
        assert!(!files.is_empty(), "{target}: no seeds");
        for (name, bytes) in files {
            // A panic here names the input: `cargo fuzz run TARGET FILE` reproduces it.
            eprintln!("replaying {name}");
            check(&bytes);
            replayed += 1;
        }
    }
    assert!(replayed >= 10);
}

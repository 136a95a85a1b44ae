//! Issue 9's list of bad inputs, end to end through the `cnrrt` binary: every bad map file,
//! problem, parameter and model is a non-zero exit with one line on stderr that names what
//! was wrong, and nothing panics; an unreachable goal is a clean `success: false` within the
//! iteration budget for every planner. (The same list through the library API is the facade's
//! `tests/bad_input.rs`.)
mod common;
use common::{assert_fails, cnrrt, scratch};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn save_mask(mask: &cnrrt_grid::Mask, file: &Path) {
    std::fs::write(file, mask.encode_png().unwrap()).unwrap();
}

fn path_str(p: &Path) -> String {
    p.to_string_lossy().into_owned()
}

#[test]
fn every_bad_map_file_is_one_line_naming_the_file_and_the_problem() {
    let dir = scratch("maps");
    let png = std::fs::read(root().join("fixtures/maps/sparse/map1.png")).unwrap();
    let mut corrupt = png.clone();
    for b in &mut corrupt[60..120] {
        *b ^= 0x55;
    }
    let files: Vec<(&str, Vec<u8>, &[&str])> = vec![
        ("empty.png", vec![], &["empty.png", "empty"]),
        (
            "truncated.png",
            png[..png.len() / 2].to_vec(),
            &["truncated.png", "cannot decode"],
        ),
        ("corrupt.png", corrupt, &["corrupt.png", "cannot decode"]),
        (
            "header.pgm",
            b"P7\n3 2\n255\n\0\0\0\0\0\0".to_vec(),
            &["header.pgm", "cannot decode"],
        ),
        (
            "short.pgm",
            b"P5\n3 2\n255\n\0\0\0".to_vec(),
            &["short.pgm", "cannot decode"],
        ),
        (
            "rows.map",
            b"type octile\nheight 3\nwidth 2\nmap\n..\n..\n".to_vec(),
            &["rows.map", "height 3", "2 rows"],
        ),
        (
            "width.map",
            b"type octile\nheight 2\nwidth 3\nmap\n..\n..\n".to_vec(),
            &["width.map", "line 5", "width 3"],
        ),
        (
            "char.map",
            b"type octile\nheight 1\nwidth 2\nmap\n.x\n".to_vec(),
            &["char.map", "'x'", "expected one of"],
        ),
        (
            "missing.yaml",
            b"image: a.pgm\nresolution: 0.05\n".to_vec(),
            &["missing.yaml", "missing field `origin`"],
        ),
        (
            "typed.yaml",
            b"image: a.pgm\nresolution: fast\norigin: [0,0,0]\noccupied_thresh: 0.6\nfree_thresh: 0.2\nnegate: 0\n".to_vec(),
            &["typed.yaml", "resolution", "expected f64"],
        ),
        (
            "noimage.yaml",
            b"image: nowhere.pgm\nresolution: 0.05\norigin: [0,0,0]\noccupied_thresh: 0.6\nfree_thresh: 0.2\nnegate: 0\n".to_vec(),
            &["noimage.yaml", "nowhere.pgm", "cannot read"],
        ),
        (
            "huge.pgm",
            b"P5\n100000 100000\n255\n\0".to_vec(),
            &["huge.pgm", "exceeds the limit of 67108864 cells"],
        ),
        (
            "huge.map",
            b"type octile\nheight 100000\nwidth 100000\nmap\n".to_vec(),
            &["huge.map", "exceeds the limit"],
        ),
        ("notes.txt", b"hello".to_vec(), &["notes.txt", "unknown map format"]),
    ];
    for (name, bytes, needles) in files {
        let file = dir.join(name);
        std::fs::write(&file, bytes).unwrap();
        for command in ["info", "corners"] {
            assert_fails(&cnrrt(&[command, "--map", &path_str(&file)]), needles);
        }
        assert_fails(
            &cnrrt(&[
                "plan",
                "--map",
                &path_str(&file),
                "--start",
                "0,0",
                "--goal",
                "1,0",
                "--planner",
                "lta-star",
            ]),
            needles,
        );
    }
    assert_fails(
        &cnrrt(&["info", "--map", &path_str(&dir.join("absent.png"))]),
        &["absent.png", "No such file"],
    );
    let folder = dir.join("maps");
    std::fs::create_dir_all(&folder).unwrap();
    assert_fails(
        &cnrrt(&["info", "--map", &path_str(&folder)]),
        &["maps", "is a directory"],
    );
}

#[test]
fn one_by_one_and_one_by_n_maps_plan_with_every_planner() {
    let dir = scratch("thin");
    let row = dir.join("row.map");
    std::fs::write(&row, "type octile\nheight 1\nwidth 9\nmap\n.........\n").unwrap();
    let dot = dir.join("dot.map");
    std::fs::write(&dot, "type octile\nheight 1\nwidth 1\nmap\n.\n").unwrap();
    let row_mask = dir.join("row-mask.png");
    save_mask(
        &cnrrt_grid::Mask::from_fn(9, 1, |_, _| true).unwrap(),
        &row_mask,
    );
    let dot_mask = dir.join("dot-mask.png");
    save_mask(
        &cnrrt_grid::Mask::from_fn(1, 1, |_, _| true).unwrap(),
        &dot_mask,
    );
    for planner in cnrrt::PlannerKind::ALL {
        for (map, mask, start, goal) in [
            (&row, &row_mask, "0,0", "8,0"),
            (&dot, &dot_mask, "0,0", "0,0"),
        ] {
            let out = cnrrt(&[
                "plan",
                "--map",
                &path_str(map),
                "--start",
                start,
                "--goal",
                goal,
                "--planner",
                planner.name(),
                "--margin",
                "0",
                "--mask",
                &path_str(mask),
                "--json",
            ]);
            let stderr = String::from_utf8_lossy(&out.stderr);
            assert!(out.status.success(), "{planner} on {map:?}: {stderr}");
            let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
            assert_eq!(v["success"], true, "{planner} on {map:?}");
            let path = v["path"].as_array().unwrap();
            assert_eq!(path.first().unwrap()[0].as_f64(), Some(0.0));
            let end = if map == &row { 8.0 } else { 0.0 };
            assert_eq!(path.last().unwrap()[0].as_f64(), Some(end));
        }
    }
    let out = cnrrt(&["info", "--map", &path_str(&dot), "--margin", "1"]);
    assert!(out.status.success());
}

/// A 40×20 map split by a wall at column 20, with a 3×3 block at rows 2..5, columns 5..8.
fn split_map(dir: &Path) -> (PathBuf, PathBuf) {
    let grid = cnrrt_grid::OccupancyGrid::from_fn(40, 20, |r, c| {
        c == 20 || ((2..5).contains(&r) && (5..8).contains(&c))
    })
    .unwrap();
    let map = dir.join("split.png");
    cnrrt_grid::io::save_map(&grid, &map).unwrap();
    let mask = dir.join("split-mask.png");
    save_mask(
        &cnrrt_grid::Mask::from_fn(40, 20, |r, _| r == 10).unwrap(),
        &mask,
    );
    (map, mask)
}

#[test]
fn bad_problems_are_one_line_and_an_unreachable_goal_is_a_clean_failure() {
    let dir = scratch("problems");
    let (map, mask) = split_map(&dir);
    let (map, mask) = (path_str(&map), path_str(&mask));
    let plan_with = |planner: &str, start: &str, goal: &str, extra: &[&str]| {
        let mut args = vec![
            "plan",
            "--map",
            &map,
            "--start",
            start,
            "--goal",
            goal,
            "--planner",
            planner,
            "--margin",
            "1",
        ];
        args.extend_from_slice(extra);
        cnrrt(&args)
    };
    let plan = |start: &str, goal: &str, extra: &[&str]| plan_with("rrt-star", start, goal, extra);
    assert_fails(&plan("-1,10", "36,10", &[]), &["start", "outside the map"]);
    assert_fails(&plan("3,10", "40,10", &[]), &["goal", "outside the map"]);
    assert_fails(&plan("3,10", "36,-0.6", &[]), &["goal", "outside the map"]);
    assert_fails(&plan("6,3", "36,10", &[]), &["start", "occupied cell"]);
    assert_fails(&plan("3,10", "20,10", &[]), &["goal", "occupied cell"]);
    // Free on the map, but next to the block: inside the margin of 1 cell.
    assert_fails(
        &plan("4,3", "36,10", &[]),
        &["start", "safety margin (1 cells)"],
    );
    for bad in ["NaN,1", "inf,3", "3,-inf", "3", "3,4,5", "a,b", ""] {
        assert_fails(&plan(bad, "36,10", &[]), &["--start", "expected X,Y"]);
        assert_fails(&plan("3,10", bad, &[]), &["--goal", "expected X,Y"]);
    }
    // Start equal to goal: the one-point path, for every planner.
    for planner in cnrrt::PlannerKind::ALL {
        let out = plan_with(planner.name(), "3,10", "3,10", &["--mask", &mask, "--json"]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["success"], true, "{planner}");
        assert_eq!(v["length"], 0.0, "{planner}");
    }
    // Unreachable: success false, no path, at most the iteration budget, exit 0.
    for planner in cnrrt::PlannerKind::ALL {
        let out = plan_with(
            planner.name(),
            "3,10",
            "36,10",
            &["--mask", &mask, "--iterations", "400", "--json"],
        );
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["success"], false, "{planner}");
        assert_eq!(v["path"], serde_json::json!([]), "{planner}");
        assert!(v["iterations"].as_u64().unwrap() <= 400, "{planner}: {v}");
        let text = plan_with(
            planner.name(),
            "3,10",
            "36,10",
            &["--mask", &mask, "--iterations", "400"],
        );
        assert!(String::from_utf8_lossy(&text.stdout).contains("success: false"));
    }
    // The learned planners with the shipped model find the goal unreachable the same way.
    if cfg!(feature = "neural") {
        for planner in ["neural-rrt-star", "convex-neural-rrt-star"] {
            let out = plan_with(planner, "3,10", "36,10", &["--json"]);
            assert!(
                out.status.success(),
                "{}",
                String::from_utf8_lossy(&out.stderr)
            );
            let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
            assert_eq!(v["success"], false, "{planner}");
        }
    }
}

#[test]
fn bad_parameters_are_one_line_naming_the_parameter() {
    let dir = scratch("params");
    let (map, mask) = split_map(&dir);
    let (map, mask) = (path_str(&map), path_str(&mask));
    let plan = |planner: &str, extra: &[&str]| {
        let mut args = vec![
            "plan",
            "--map",
            &map,
            "--start",
            "3,10",
            "--goal",
            "16,10",
            "--planner",
            planner,
            "--mask",
            &mask,
        ];
        args.extend_from_slice(extra);
        cnrrt(&args)
    };
    let cases: &[(&[&str], &[&str])] = &[
        (&["--margin", "-1"], &["safety margin -1", ">= 0"]),
        (&["--margin", "NaN"], &["safety margin NaN"]),
        (&["--margin", "inf"], &["safety margin inf"]),
        // A margin larger than the map swallows every free cell: the start is in it.
        (&["--margin", "1e9"], &["start", "safety margin"]),
        (&["--step", "0"], &["step = 0", "> 0"]),
        (&["--step", "-5"], &["step = -5"]),
        (&["--step", "NaN"], &["step = NaN"]),
        (&["--radius", "0"], &["radius = 0", "> 0"]),
        (&["--radius", "-1"], &["radius = -1"]),
        (&["--iterations", "0"], &["iterations", "at least 1"]),
        (&["--iterations", "-3"], &["--iterations", "-3"]),
        (
            &["--alpha-explore", "-0.1"],
            &["alpha_explore = -0.1", "[0, 1]"],
        ),
        (&["--alpha-explore", "1.5"], &["alpha_explore = 1.5"]),
        (&["--alpha-pred", "2"], &["alpha_pred = 2", "[0, 1]"]),
        (&["--alpha-pred", "NaN"], &["alpha_pred = NaN"]),
        (&["--neural-alpha", "-1"], &["neural_alpha = -1", "[0, 1]"]),
        (&["--seed", "x"], &["--seed", "x"]),
        (
            &["--profile", "fast"],
            &["fast", "expected paper or practical"],
        ),
        (
            &["--rescue-region", "sideways"],
            &["sideways", "expected uniform or path-region"],
        ),
        (
            &["--frame", "tiles"],
            &["tiles", "expected squash, native, native:N, auto"],
        ),
        (&["--frame", "native:100"], &["native:100", "N >= 224"]),
        (&["--frame", "auto:100"], &["auto:100", "S and N >= 224"]),
        (
            &["--frame", "detail:512:x:2"],
            &["detail:512:x:2", "B a whole number of map cells"],
        ),
    ];
    for (extra, needles) in cases {
        for planner in ["rrt-star", "convex-neural-rrt-star", "lta-star"] {
            assert_fails(&plan(planner, extra), needles);
        }
    }
    assert_fails(&plan("fastest", &[]), &["fastest", "expected one of"]);
    let wrong_mask = dir.join("small-mask.png");
    save_mask(
        &cnrrt_grid::Mask::from_fn(4, 4, |_, _| true).unwrap(),
        &wrong_mask,
    );
    assert_fails(
        &cnrrt(&[
            "plan",
            "--map",
            &map,
            "--start",
            "3,10",
            "--goal",
            "16,10",
            "--planner",
            "neural-rrt-star",
            "--mask",
            &path_str(&wrong_mask),
        ]),
        &["mask is 4x4", "40x20"],
    );
}

#[test]
fn every_bad_model_is_one_line_naming_the_model() {
    if !cfg!(feature = "neural") {
        return;
    }
    let dir = scratch("models");
    let (map, _) = split_map(&dir);
    let map = path_str(&map);
    let shipped = std::fs::read(root().join("fixtures/models/guidance.onnx")).unwrap();
    let test_models = root().join("crates/cnrrt-predict/tests/models");
    let truncated = dir.join("truncated.onnx");
    std::fs::write(&truncated, &shipped[..shipped.len() / 3]).unwrap();
    let text = dir.join("text.onnx");
    std::fs::write(&text, "this is not a model\n").unwrap();
    let empty = dir.join("empty.onnx");
    std::fs::write(&empty, b"").unwrap();
    let mut corrupt = shipped.clone();
    for b in corrupt.iter_mut().skip(100).step_by(7).take(4000) {
        *b = !*b;
    }
    let corrupt_file = dir.join("corrupt.onnx");
    std::fs::write(&corrupt_file, &corrupt).unwrap();
    let cases: Vec<(PathBuf, Vec<&str>)> = vec![
        (dir.join("absent.onnx"), vec!["absent.onnx"]),
        (dir.clone(), vec!["models"]),
        (empty, vec!["empty.onnx"]),
        (text, vec!["text.onnx"]),
        (truncated, vec!["truncated.onnx"]),
        (corrupt_file, vec!["corrupt.onnx"]),
        (
            test_models.join("one_input_channel.onnx"),
            vec!["one_input_channel.onnx", "channel"],
        ),
        (
            test_models.join("wrong_input_size.onnx"),
            vec!["wrong_input_size.onnx", "input"],
        ),
        (
            test_models.join("three_output_channels.onnx"),
            vec!["three_output_channels.onnx", "output"],
        ),
        (
            test_models.join("half_size_output.onnx"),
            vec!["half_size_output.onnx", "output"],
        ),
    ];
    for (model, needles) in &cases {
        for planner in ["neural-rrt-star", "convex-neural-rrt-star"] {
            let out = cnrrt(&[
                "plan",
                "--map",
                &map,
                "--start",
                "3,10",
                "--goal",
                "16,10",
                "--planner",
                planner,
                "--model",
                &path_str(model),
            ]);
            assert_fails(&out, needles);
        }
    }
}

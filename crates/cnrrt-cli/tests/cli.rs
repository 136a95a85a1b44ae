//! The `cnrrt` binary end to end: outputs, and the one-line error contract of
//! docs/conventions.md ("The command-line contract").
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

mod common;
use common::{assert_fails, cnrrt, scratch};

#[track_caller]
fn assert_one_line_error(out: &Output, needle: &str) {
    assert_fails(out, &[needle]);
}

/// The JSON a successful run printed; a failed run fails the test with its stderr.
#[track_caller]
fn success_json(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

/// A JSON `[[x, y], ...]` array as points.
fn json_path(v: &serde_json::Value) -> Vec<cnrrt_core::Point> {
    v.as_array()
        .expect("an array of points")
        .iter()
        .map(|p| cnrrt_core::Point::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
        .collect()
}

fn write_ascii_map(dir: &Path) -> PathBuf {
    // 10×6 with a 2×2 block: 4 of 60 cells occupied.
    let grid = cnrrt_grid::OccupancyGrid::from_ascii(
        "..........\n..........\n....##....\n....##....\n..........\n..........",
    )
    .unwrap();
    let path = dir.join("block.png");
    cnrrt_grid::io::save_map(&grid, &path).unwrap();
    path
}

#[test]
fn info_reports_size_and_fractions() {
    let dir = scratch("info");
    let map = write_ascii_map(&dir);
    let out = cnrrt(&[
        "info",
        "--map",
        map.to_str().unwrap(),
        "--margin",
        "1",
        "--json",
    ]);
    let v = success_json(&out);
    assert_eq!(v["width"], 10);
    assert_eq!(v["height"], 6);
    let occ = v["occupied_fraction"].as_f64().unwrap();
    assert!((occ - 4.0 / 60.0).abs() < 1e-12);
    // Margin 1 adds the 8 edge-adjacent cells around the 2×2 block (corners are at √2 > 1).
    let inflated = v["inflated_occupied_fraction"].as_f64().unwrap();
    assert!((inflated - 12.0 / 60.0).abs() < 1e-12);

    let text = cnrrt(&["info", "--map", map.to_str().unwrap()]);
    assert!(text.status.success());
    let text = String::from_utf8(text.stdout).unwrap();
    assert!(text.contains("10 x 6"), "{text}");
}

#[test]
fn inflate_writes_the_inflated_grid() {
    let dir = scratch("inflate");
    let map = write_ascii_map(&dir);
    let out_path = dir.join("inflated.map");
    let out = cnrrt(&[
        "inflate",
        "--map",
        map.to_str().unwrap(),
        "--margin",
        "1",
        "--out",
        out_path.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let written = cnrrt_grid::io::load_map(&out_path).unwrap();
    let expected = cnrrt_grid::io::load_map(&map)
        .unwrap()
        .inflate(1.0)
        .unwrap();
    assert_eq!(written, expected);
}

#[test]
/// Bad map files: `tests/bad_input.rs`. Here, the other commands' arguments.
fn bad_arguments_to_info_and_inflate_are_one_line() {
    let dir = scratch("errors");
    let map = write_ascii_map(&dir);
    let map = map.to_str().unwrap();
    assert_one_line_error(
        &cnrrt(&["info", "--map", map, "--margin", "-2"]),
        "safety margin -2",
    );
    assert_one_line_error(&cnrrt(&["info", "--map", map, "--margin", "NaN"]), "NaN");
    assert_one_line_error(&cnrrt(&["info", "--map", map, "--margin", "abc"]), "abc");
    let bad_ext = dir.join("out.txt");
    assert_one_line_error(
        &cnrrt(&["inflate", "--map", map, "--out", bad_ext.to_str().unwrap()]),
        "out.txt",
    );
    assert_one_line_error(&cnrrt(&["frobnicate"]), "frobnicate");
    assert_one_line_error(&cnrrt(&["info"]), "--map");
}

#[test]
fn corners_json_lists_the_rule_s_cells_in_spec_coordinates() {
    let dir = scratch("corners");
    // 12 wide, 8 high; a 2×3 block at rows 3..5, cols 4..7: corners at the 4 diagonal cells.
    let grid = cnrrt_grid::OccupancyGrid::from_fn(12, 8, |r, c| {
        (3..5).contains(&r) && (4..7).contains(&c)
    })
    .unwrap();
    let path = dir.join("block.map");
    cnrrt_grid::io::save_map(&grid, &path).unwrap();
    let out = cnrrt(&[
        "corners",
        "--map",
        path.to_str().unwrap(),
        "--margin",
        "0",
        "--json",
    ]);
    let v = success_json(&out);
    assert_eq!(v["margin"], 0.0);
    // Row-major order; each point is [x = col, y = row].
    let expected = serde_json::json!([[3.0, 2.0], [7.0, 2.0], [3.0, 5.0], [7.0, 5.0]]);
    assert_eq!(v["corners"], expected);

    let text = cnrrt(&["corners", "--map", path.to_str().unwrap(), "--margin", "0"]);
    assert_eq!(
        String::from_utf8(text.stdout).unwrap(),
        "3,2\n7,2\n3,5\n7,5\n"
    );
    assert_one_line_error(
        &cnrrt(&["corners", "--map", path.to_str().unwrap(), "--margin", "-1"]),
        "-1",
    );
}

#[test]
fn generate_writes_the_map_and_its_scenario() {
    let dir = scratch("generate");
    let png = dir.join("maps").join("h.png");
    std::fs::create_dir_all(png.parent().unwrap()).unwrap();
    let json = dir.join("scen.json");
    let args = |p: &Path, j: &Path| {
        cnrrt(&[
            "generate",
            "--density",
            "hard",
            "--seed",
            "42",
            "--out",
            p.to_str().unwrap(),
            "--scenario",
            j.to_str().unwrap(),
        ])
    };
    let out = args(&png, &json);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let first = std::fs::read(&png).unwrap();
    // Same seed, same bytes.
    assert!(args(&png, &json).status.success());
    assert_eq!(std::fs::read(&png).unwrap(), first);

    let scen: Vec<cnrrt_grid::generate::Scenario> =
        cnrrt_grid::scenarios::load_scenarios(&json).unwrap();
    assert_eq!(scen[0].map, "maps/h.png");
    assert_eq!(scen[0].density, cnrrt_grid::generate::Density::Hard);
    assert_eq!((scen[0].margin, scen[0].seed), (2.0, Some(42)));
    let raw = cnrrt_grid::io::load_map(&png).unwrap();
    let planning = raw.inflate(2.0).unwrap();
    use cnrrt_core::Validity;
    let pt = |[x, y]: [f64; 2]| cnrrt_core::Point::new(x, y);
    assert!(
        planning.is_valid_point(&pt(scen[0].start)) && planning.is_valid_point(&pt(scen[0].goal))
    );

    assert_one_line_error(
        &cnrrt(&[
            "generate",
            "--density",
            "dense",
            "--seed",
            "1",
            "--out",
            "x.png",
        ]),
        "dense",
    );
    assert_one_line_error(
        &cnrrt(&[
            "generate",
            "--density",
            "hard",
            "--seed",
            "-1",
            "--out",
            "x.png",
        ]),
        "-1",
    );
}

fn fixture(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/maps")
        .join(name)
        .to_string_lossy()
        .into_owned()
}

#[test]
fn plan_prints_the_spec_json_and_is_reproducible() {
    let map = fixture("hard/map1.png");
    let run = |seed: &str| {
        cnrrt(&[
            "plan",
            "--map",
            &map,
            "--start",
            "82,26",
            "--goal",
            "206,116",
            "--planner",
            "rrt-star",
            "--profile",
            "paper",
            "--seed",
            seed,
            "--json",
        ])
    };
    let out = run("3");
    let v = success_json(&out);
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    let mut expected = vec![
        "planner",
        "profile",
        "map",
        "margin",
        "seed",
        "start",
        "goal",
        "success",
        "path",
        "length",
        "smoothness",
        "time_s",
        "iterations",
        "inference_s",
    ];
    expected.sort();
    let mut keys_sorted = keys.clone();
    keys_sorted.sort();
    assert_eq!(keys_sorted, expected);
    assert_eq!(v["planner"], "rrt-star");
    assert_eq!(v["profile"], "paper");
    assert_eq!(v["margin"], 2.0);
    assert_eq!(v["seed"], 3);
    assert_eq!(v["iterations"], 1000);
    assert_eq!(v["start"], serde_json::json!([82.0, 26.0]));
    assert_eq!(v["success"], true);
    let path = json_path(&v["path"]);
    assert_eq!(path.first(), Some(&cnrrt_core::Point::new(82.0, 26.0)));
    assert_eq!(path.last(), Some(&cnrrt_core::Point::new(206.0, 116.0)));
    let planning = cnrrt_grid::io::load_map(&map)
        .unwrap()
        .inflate(2.0)
        .unwrap();
    assert!(cnrrt_grid::reference::is_valid_path_brute_force(
        &planning, &path
    ));
    assert!((v["length"].as_f64().unwrap() - cnrrt_core::path_length(&path)).abs() < 1e-9);
    // Same seed, same path; the flags override the paper's parameters.
    let again: serde_json::Value = serde_json::from_slice(&run("3").stdout).unwrap();
    assert_eq!(again["path"], v["path"]);
    let short = cnrrt(&[
        "plan",
        "--map",
        &map,
        "--start",
        "82,26",
        "--goal",
        "206,116",
        "--planner",
        "informed-rrt-star",
        "--iterations",
        "50",
        "--step",
        "3",
        "--radius",
        "4",
        "--json",
    ]);
    let s: serde_json::Value = serde_json::from_slice(&short.stdout).unwrap();
    assert_eq!(s["iterations"], 50);
    // No profile named: the practical one, valid, reproducible, and within 5 % of the LTA*
    // optimum (the paper profile's RRT* is typically 20–30 % above it).
    // The same query with other flags, as JSON.
    let json = |extra: &[&str]| {
        let mut args = vec![
            "plan", "--map", &map, "--start", "82,26", "--goal", "206,116", "--json",
        ];
        args.extend_from_slice(extra);
        let out = cnrrt(&args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice::<serde_json::Value>(&out.stdout).unwrap()
    };
    let practical = || json(&["--planner", "rrt-star", "--seed", "3"]);
    let p = practical();
    assert_eq!(p["profile"], "practical");
    assert_eq!(p["success"], true);
    let p_path = json_path(&p["path"]);
    assert!(cnrrt_grid::reference::is_valid_path_brute_force(
        &planning, &p_path
    ));
    let lta = json(&["--planner", "lta-star"]);
    assert!(p["length"].as_f64().unwrap() <= 1.05 * lta["length"].as_f64().unwrap());
    assert_eq!(practical()["path"], p["path"]);
}

#[test]
fn plan_reports_an_unreachable_goal_and_needs_tract_for_the_model() {
    let dir = scratch("plan");
    // A wall splits the map: the goal is unreachable, success is false and the exit is 0.
    let grid = cnrrt_grid::OccupancyGrid::from_fn(40, 20, |_, c| c == 20).unwrap();
    let map = dir.join("split.png");
    cnrrt_grid::io::save_map(&grid, &map).unwrap();
    let map = map.to_str().unwrap();
    // The practical profile (the default) answers at once from the flood fill; the paper
    // profile spends its budget first.
    for (profile, iterations) in [("practical", 0), ("paper", 300)] {
        let out = cnrrt(&[
            "plan",
            "--map",
            map,
            "--start",
            "3,10",
            "--goal",
            "36,10",
            "--planner",
            "rrt-star",
            "--margin",
            "0",
            "--iterations",
            "300",
            "--profile",
            profile,
            "--json",
        ]);
        let v = success_json(&out);
        assert_eq!(v["success"], false);
        assert_eq!(v["path"], serde_json::json!([]));
        assert_eq!(v["iterations"], iterations, "{profile}");
    }

    // The bad problems and parameters: tests/bad_input.rs.
    let out = cnrrt(&[
        "plan",
        "--map",
        map,
        "--start",
        "3,10",
        "--goal",
        "16,10",
        "--planner",
        "convex-neural-rrt-star",
        "--margin",
        "0",
    ]);
    // Without tract there is no model to fall back on: a learned planner needs --mask.
    if cfg!(feature = "neural") {
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    } else {
        assert_one_line_error(&out, "not available");
    }
}

#[test]
fn plan_with_a_mask_runs_the_learned_planners() {
    let dir = scratch("mask");
    let map = fixture("sparse/map1.png");
    let raw = cnrrt_grid::io::load_map(&map).unwrap();
    // A band along the straight line from start to goal: a crude but valid prediction.
    let (s, g) = ((0.0, 82.0), (204.0, 6.0));
    let mask = cnrrt_grid::Mask::from_fn(raw.width(), raw.height(), |r, c| {
        let (px, py) = (c as f64 - s.0, r as f64 - s.1);
        let (dx, dy) = (g.0 - s.0, g.1 - s.1);
        let t = ((px * dx + py * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
        (px - t * dx).hypot(py - t * dy) <= 8.0
    })
    .unwrap();
    let mask_path = dir.join("mask.png");
    std::fs::write(&mask_path, mask.encode_png().unwrap()).unwrap();
    for planner in [
        "neural-rrt-star",
        "neural-informed-rrt-star",
        "convex-neural-rrt-star",
    ] {
        let out = cnrrt(&[
            "plan",
            "--map",
            &map,
            "--start",
            "0,82",
            "--goal",
            "204,6",
            "--planner",
            planner,
            "--mask",
            mask_path.to_str().unwrap(),
            "--json",
        ]);
        assert!(
            out.status.success(),
            "{planner}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["success"], true, "{planner}");
    }
}

#[test]
fn plan_with_lta_star_reports_nodes_expanded_and_clean_failures() {
    let map = fixture("medium/map2.png");
    let out = cnrrt(&[
        "plan",
        "--map",
        &map,
        "--start",
        "6,2",
        "--goal",
        "221,120",
        "--planner",
        "lta-star",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|_| panic!("{}", String::from_utf8_lossy(&out.stderr)));
    assert_eq!(v["planner"], "lta-star");
    assert!(v["iterations"].as_u64().unwrap() >= 1);
    if v["success"] == true {
        let planning = cnrrt_grid::io::load_map(&map)
            .unwrap()
            .inflate(2.0)
            .unwrap();
        let path = json_path(&v["path"]);
        assert!(cnrrt_grid::reference::is_valid_path_brute_force(
            &planning, &path
        ));
    }
    let dir = scratch("lta");
    let split = cnrrt_grid::OccupancyGrid::from_fn(40, 20, |_, c| c == 20).unwrap();
    let split_map = dir.join("split.map");
    cnrrt_grid::io::save_map(&split, &split_map).unwrap();
    let out = cnrrt(&[
        "plan",
        "--map",
        split_map.to_str().unwrap(),
        "--start",
        "3,10",
        "--goal",
        "36,10",
        "--planner",
        "lta-star",
        "--margin",
        "0",
        "--json",
    ]);
    let v = success_json(&out);
    assert_eq!(v["success"], false);
    assert_eq!(v["path"], serde_json::json!([]));
    let text = cnrrt(&[
        "plan",
        "--map",
        split_map.to_str().unwrap(),
        "--start",
        "3,10",
        "--goal",
        "36,10",
        "--planner",
        "lta-star",
        "--margin",
        "0",
    ]);
    assert!(
        String::from_utf8(text.stdout)
            .unwrap()
            .contains("success: false")
    );
}

#[test]
fn plan_draws_an_svg_with_a_legend() {
    let dir = scratch("svg");
    let svg = dir.join("plan.svg");
    let out = cnrrt(&[
        "plan",
        "--map",
        &fixture("sparse/map1.png"),
        "--start",
        "0,82",
        "--goal",
        "204,6",
        "--planner",
        "rrt-star",
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg") && text.trim_end().ends_with("</svg>"));
    for needle in [
        "polyline",
        "<line",
        "convex corner",
        "safety margin",
        "start",
        "goal",
    ] {
        assert!(text.contains(needle), "{needle} missing");
    }
    let bad = cnrrt(&[
        "plan",
        "--map",
        &fixture("sparse/map1.png"),
        "--start",
        "0,82",
        "--goal",
        "204,6",
        "--planner",
        "rrt-star",
        "--svg",
        "/nonexistent/dir/plan.svg",
    ]);
    assert_one_line_error(&bad, "plan.svg");
}

#[test]
fn a_closed_pipe_ends_quietly() {
    use std::io::Read;
    use std::process::Stdio;
    // Isolated cells every 3 cells: 8 corners each, megabytes of output, far more than a pipe
    // buffers, so the writer meets the closed pipe.
    let dir = scratch("pipe");
    let dots =
        cnrrt_grid::OccupancyGrid::from_fn(600, 600, |r, c| r % 3 == 1 && c % 3 == 1).unwrap();
    let map = dir.join("dots.png");
    cnrrt_grid::io::save_map(&dots, &map).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_cnrrt"))
        .args(["corners", "--map", map.to_str().unwrap(), "--margin", "0"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 8];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap(); // then the pipe closes
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(out.status.success(), "{stderr}");
}

#[cfg(all(feature = "neural", feature = "png"))]
#[test]
fn learned_planners_run_the_shipped_model_without_a_mask() {
    let map = fixture("hard/map1.png");
    let dir = scratch("neural");
    let picture = dir.join("plan.png");
    for planner in [
        "neural-rrt-star",
        "neural-informed-rrt-star",
        "convex-neural-rrt-star",
    ] {
        let mut args = vec![
            "plan",
            "--map",
            &map,
            "--start",
            "82,26",
            "--goal",
            "206,116",
            "--planner",
            planner,
            "--seed",
            "1",
            "--json",
        ];
        let pic = picture.to_string_lossy().into_owned();
        if planner == "convex-neural-rrt-star" {
            args.extend(["--svg", pic.as_str()]);
        }
        let out = cnrrt(&args);
        let v = success_json(&out);
        assert_eq!(v["planner"], planner);
        let inference = v["inference_s"].as_f64().expect("inference_s is a number");
        let time = v["time_s"].as_f64().unwrap();
        assert!(
            inference > 0.0 && inference <= time,
            "inference {inference} time {time}"
        );
        if v["success"] == true {
            let path = json_path(&v["path"]);
            let raw = cnrrt_grid::io::load_map(&map).unwrap();
            let grid = raw.inflate(2.0).unwrap();
            assert!(cnrrt_grid::reference::is_valid_path_brute_force(
                &grid, &path
            ));
        }
    }
    let png = std::fs::read(&picture).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    // Classical planners report no inference.
    let out = cnrrt(&[
        "plan",
        "--map",
        &map,
        "--start",
        "82,26",
        "--goal",
        "206,116",
        "--planner",
        "rrt-star",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["inference_s"].is_null());
}

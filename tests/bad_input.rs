//! Issue 9's list of bad inputs through the library API: every bad problem, parameter and
//! model is a typed error whose message names what was wrong and what was expected; an
//! unreachable goal is a `Solution` without a path within the budget for every planner.
//! (Map files: `crates/cnrrt-grid/tests/io.rs`; the same list through the binary:
//! `crates/cnrrt-cli/tests/bad_input.rs`.)
use cnrrt::Query;
use cnrrt::core::{ConfigError, Point, ProblemError};
use cnrrt::core::{Problem, RrtStarConfig, Solution};
use cnrrt::grid::{GridError, Mask, OccupancyGrid, io};
use cnrrt::{Guidance, PlanError, PlanOptions, PlannerKind, PreparedMap, SamplerOptions};

/// 40×20, a wall at column 20, a 3×3 block at rows 2..5, columns 5..8.
fn split() -> OccupancyGrid {
    OccupancyGrid::from_fn(40, 20, |r, c| {
        c == 20 || ((2..5).contains(&r) && (5..8).contains(&c))
    })
    .unwrap()
}

fn band() -> Mask {
    Mask::from_fn(40, 20, |r, _| r == 10).unwrap()
}

fn query(start: (f64, f64), goal: (f64, f64)) -> Query {
    Query::new(Point::new(start.0, start.1), Point::new(goal.0, goal.1))
}

/// `query` checked on `split()` with margin 1.
fn problem(start: (f64, f64), goal: (f64, f64)) -> Result<Problem, PlanError> {
    PreparedMap::new(split(), 1.0)?.problem(&query(start, goal))
}

/// Plans on `map` with the paper's profile, `config` and `sampler`, guided by `mask`.
fn run(
    map: &PreparedMap,
    kind: PlannerKind,
    q: &Query,
    mask: &Mask,
    config: &RrtStarConfig,
    sampler: &SamplerOptions,
    seed: u64,
) -> Result<Solution, PlanError> {
    let options = PlanOptions {
        config: Some(config.clone()),
        sampler: Some(*sampler),
        ..PlanOptions::paper(seed)
    };
    Ok(map.plan(kind, q, Guidance::Mask(mask), &options)?.solution)
}

#[track_caller]
fn message(e: PlanError, needles: &[&str]) {
    let text = e.to_string();
    for n in needles {
        assert!(text.contains(n), "{n:?} not in {text:?}");
    }
    assert!(
        text.contains("expected"),
        "says what was expected: {text:?}"
    );
}

#[test]
fn bad_problems_are_typed_errors() {
    let bounds = |e| matches!(e, PlanError::Problem(ProblemError::OutOfBounds { .. }));
    assert!(bounds(problem((-1.0, 10.0), (36.0, 10.0)).unwrap_err()));
    assert!(bounds(problem((3.0, 10.0), (40.0, 10.0)).unwrap_err()));
    assert!(bounds(problem((3.0, 10.0), (36.0, -0.6)).unwrap_err()));
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let e = problem((bad, 10.0), (36.0, 10.0)).unwrap_err();
        assert!(
            matches!(
                e,
                PlanError::Problem(ProblemError::NonFinite { which: "start", .. })
            ),
            "{e}"
        );
        let e = problem((3.0, 10.0), (36.0, bad)).unwrap_err();
        assert!(matches!(
            e,
            PlanError::Problem(ProblemError::NonFinite { which: "goal", .. })
        ));
    }
    let e = problem((6.0, 3.0), (36.0, 10.0)).unwrap_err();
    assert!(matches!(
        e,
        PlanError::Problem(ProblemError::InCollision { which: "start", .. })
    ));
    message(e, &["start", "occupied"]);
    let e = problem((4.0, 3.0), (36.0, 10.0)).unwrap_err();
    assert!(matches!(
        e,
        PlanError::Problem(ProblemError::InMargin { which: "start", margin, .. }) if margin == 1.0
    ));
    message(e, &["start", "safety margin"]);
    let e = problem((3.0, 10.0), (20.0, 10.0)).unwrap_err();
    assert!(matches!(
        e,
        PlanError::Problem(ProblemError::InCollision { which: "goal", .. })
    ));
}

#[test]
fn bad_margins_are_typed_errors_and_a_huge_one_swallows_the_start() {
    for bad in [-1.0, f64::NAN, f64::INFINITY] {
        let e = PreparedMap::new(split(), bad);
        assert!(
            matches!(e, Err(PlanError::Grid(GridError::InvalidMargin { .. }))),
            "{e:?}"
        );
        message(e.unwrap_err(), &["safety margin"]);
    }
    let huge = PreparedMap::new(split(), 1e9).unwrap();
    let e = huge.problem(&query((3.0, 10.0), (16.0, 10.0))).unwrap_err();
    assert!(
        matches!(e, PlanError::Problem(ProblemError::InMargin { .. })),
        "{e}"
    );
}

#[test]
fn bad_settings_are_typed_errors_for_every_planner() {
    let map = PreparedMap::new(split(), 1.0).unwrap();
    let q = query((3.0, 10.0), (16.0, 10.0));
    let mask = band();
    for kind in PlannerKind::ALL {
        let run = |config: &RrtStarConfig, options: &SamplerOptions| {
            run(&map, kind, &q, &mask, config, options, 0)
        };
        let paper = kind.paper_config();
        let defaults = SamplerOptions::default();
        let positive = |name, value: f64| {
            let mut c = paper.clone();
            match name {
                "step" => c.step = value,
                _ => c.radius = value,
            }
            let e = run(&c, &defaults).unwrap_err();
            assert!(
                matches!(e, PlanError::Config(ConfigError::Positive { name: n, .. }) if n == name),
                "{kind} {name} = {value}: {e}"
            );
        };
        for v in [0.0, -5.0, f64::NAN, f64::INFINITY] {
            positive("step", v);
            positive("radius", v);
        }
        let zero = cnrrt::core::RrtStarConfig {
            max_iterations: 0,
            ..paper.clone()
        };
        let e = run(&zero, &defaults).unwrap_err();
        assert!(
            matches!(e, PlanError::Config(ConfigError::Zero { .. })),
            "{kind}: {e}"
        );
        for v in [-0.1, 1.5, f64::NAN] {
            for options in [
                SamplerOptions {
                    alpha_explore: v,
                    ..defaults
                },
                SamplerOptions {
                    alpha_pred: v,
                    ..defaults
                },
                SamplerOptions {
                    neural_alpha: v,
                    ..defaults
                },
                SamplerOptions {
                    rescue_share: v,
                    ..defaults
                },
                SamplerOptions {
                    uniform_share: v,
                    ..defaults
                },
            ] {
                let e = run(&paper, &options).unwrap_err();
                assert!(
                    matches!(e, PlanError::Config(ConfigError::Probability { .. })),
                    "{kind}: {e}"
                );
                message(e, &["[0, 1]"]);
            }
        }
        for v in [-1.0, f64::NAN, f64::INFINITY] {
            let jitter = SamplerOptions {
                corner_jitter: v,
                ..defaults
            };
            let e = run(&paper, &jitter).unwrap_err();
            assert!(
                matches!(e, PlanError::Config(ConfigError::NonNegative { .. })),
                "{kind}: {e}"
            );
            message(e, &["corner_jitter"]);
        }
    }
    let small = Mask::from_fn(4, 4, |_, _| true).unwrap();
    let e = map
        .plan(
            PlannerKind::NeuralRrtStar,
            &q,
            Guidance::Mask(&small),
            &PlanOptions::paper(0),
        )
        .unwrap_err();
    assert!(matches!(e, PlanError::MaskSize { .. }), "{e}");
}

#[test]
fn start_equal_to_goal_and_an_unreachable_goal_are_clean_results_for_every_planner() {
    let mask = band();
    let map = PreparedMap::new(split(), 1.0).unwrap();
    let same = query((3.0, 10.0), (3.0, 10.0));
    let cut = query((3.0, 10.0), (36.0, 10.0));
    let defaults = SamplerOptions::default();
    for kind in PlannerKind::ALL {
        let mut config = kind.paper_config();
        config.max_iterations = 300;
        let s = run(&map, kind, &same, &mask, &config, &defaults, 1).unwrap();
        assert!(s.is_success(), "{kind}");
        assert_eq!(s.length, 0.0, "{kind}");
        assert_eq!(s.path.first(), Some(&same.start));
        assert_eq!(s.path.last(), Some(&same.goal));
        let s = run(&map, kind, &cut, &mask, &config, &defaults, 1).unwrap();
        assert!(!s.is_success(), "{kind}: a path through a wall");
        assert!(s.path.is_empty(), "{kind}");
        assert!(s.iterations <= 300, "{kind}: {} iterations", s.iterations);
    }
}

#[test]
fn one_by_one_and_one_by_n_maps_plan() {
    let row = io::parse_movingai_map(b"type octile\nheight 1\nwidth 9\nmap\n.........\n").unwrap();
    let dot = io::parse_movingai_map(b"type octile\nheight 1\nwidth 1\nmap\n.\n").unwrap();
    for kind in PlannerKind::ALL {
        for (grid, goal) in [(&row, 8.0), (&dot, 0.0)] {
            let map = PreparedMap::new(grid.clone(), 0.0).unwrap();
            let q = Query::new(Point::new(0.0, 0.0), Point::new(goal, 0.0));
            let mask = Mask::from_fn(grid.width(), 1, |_, _| true).unwrap();
            let s = map
                .plan(kind, &q, Guidance::Mask(&mask), &PlanOptions::paper(0))
                .unwrap()
                .solution;
            assert!(s.is_success(), "{kind} on {}x1", grid.width());
            assert!(
                cnrrt::grid::reference::is_valid_path_brute_force(map.planning(), &s.path),
                "{kind}"
            );
            assert!(s.length >= goal, "{kind}: {}", s.length);
            if kind == PlannerKind::LtaStar {
                assert_eq!(s.length, goal);
            }
        }
    }
}

#[cfg(feature = "neural")]
#[test]
fn every_bad_model_is_a_typed_error_naming_the_file() {
    use cnrrt::predict::PredictError;
    use std::path::Path;
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("cnrrt-bad-models-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let shipped = std::fs::read(root.join("fixtures/models/guidance.onnx")).unwrap();
    let write = |name: &str, bytes: &[u8]| {
        let p = dir.join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    };
    let tests = root.join("crates/cnrrt-predict/tests/models");
    let cases = [
        (write("empty.onnx", b""), "not onnx"),
        (write("text.onnx", b"not a model at all"), "not onnx"),
        (
            write("truncated.onnx", &shipped[..shipped.len() / 3]),
            "not onnx",
        ),
        (tests.join("one_input_channel.onnx"), "input channels"),
        (tests.join("wrong_input_size.onnx"), "input shape"),
        (tests.join("three_output_channels.onnx"), "output channels"),
        (tests.join("half_size_output.onnx"), "output shape"),
    ];
    let absent = dir.join("absent.onnx");
    let e = cnrrt::load_predictor(Some(&absent)).unwrap_err();
    assert!(
        matches!(&e, PlanError::ModelNotFound(looked) if looked == std::slice::from_ref(&absent))
    );
    assert!(e.to_string().contains("absent.onnx"), "{e}");
    let e = cnrrt::load_predictor(Some(&dir)).unwrap_err();
    assert!(e.to_string().contains(dir.to_str().unwrap()), "{e}");
    for (file, kind) in cases {
        let e = cnrrt::load_predictor(Some(&file)).unwrap_err();
        let PlanError::Predict(inner) = &e else {
            panic!("{file:?}: {e}");
        };
        let matched = match &**inner {
            PredictError::Io { .. } => "io",
            PredictError::NotOnnx { .. } => "not onnx",
            PredictError::InputChannels { .. } => "input channels",
            PredictError::InputShape { .. } => "input shape",
            PredictError::OutputChannels { .. } => "output channels",
            PredictError::OutputShape { .. } => "output shape",
            other => panic!("{file:?}: unexpected {other}"),
        };
        assert_eq!(matched, kind, "{file:?}: {e}");
        let name = file.file_name().unwrap().to_str().unwrap();
        assert!(e.to_string().contains(name), "{e}");
    }
}

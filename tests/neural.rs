//! The learned planners through the facade with the shipped model: every fixture problem,
//! checked by the brute-force validity reference, plus the model lookup and the noise.
#![cfg(feature = "neural")]
use cnrrt::core::{Point, Solution};
use cnrrt::grid::reference;
use cnrrt::{Guidance, Noise, PlanError, PlanOptions, PlannerKind, Prediction, Predictor};
use std::path::Path;
use std::sync::OnceLock;

mod common;
use common::{Case, fixture_cases};

const LEARNED: [PlannerKind; 3] = [
    PlannerKind::NeuralRrtStar,
    PlannerKind::NeuralInformedRrtStar,
    PlannerKind::ConvexNeuralRrtStar,
];

fn predictor() -> &'static Predictor {
    static P: OnceLock<Predictor> = OnceLock::new();
    P.get_or_init(|| {
        cnrrt::load_predictor(None).expect("the shipped model is found from the repository")
    })
}

fn fixtures() -> Vec<(String, Case)> {
    fixture_cases()
}

/// The shipped model's prediction for `q`.
fn predict(q: &Case) -> Prediction {
    q.map.predict(predictor(), &q.query).unwrap()
}

/// `kind` on the paper profile with `options` (the profile's otherwise), guided by `prediction`.
fn with_prediction(
    q: &Case,
    kind: PlannerKind,
    prediction: &Prediction,
    options: &PlanOptions,
) -> Result<Solution, PlanError> {
    Ok(q.map
        .plan(kind, &q.query, Guidance::Prediction(prediction), options)?
        .solution)
}

#[test]
fn learned_planners_find_valid_paths_on_every_fixture() {
    let options = PlanOptions::paper(0);
    for (name, q) in fixtures() {
        let prediction = predict(&q);
        for kind in LEARNED {
            let s = with_prediction(&q, kind, &prediction, &options).unwrap();
            if !s.is_success() {
                // Success rates are the bench's business (docs/results); a failure must be clean.
                assert!(
                    s.path.is_empty() && s.length.is_infinite(),
                    "{kind} on {name}"
                );
                continue;
            }
            assert_eq!(s.path.first(), Some(&q.problem.start));
            assert_eq!(s.path.last(), Some(&q.problem.goal));
            assert!(
                reference::is_valid_path_brute_force(q.planning(), &s.path),
                "{kind} on {name}: invalid path"
            );
            let inference = s.inference.expect("learned planners report inference");
            assert!(inference <= s.elapsed);
            let straight = q.problem.straight_line_distance();
            assert!(s.length >= straight - 1e-9);
            // Same seed, same path.
            let again = with_prediction(&q, kind, &prediction, &options).unwrap();
            assert_eq!(again.path, s.path);
        }
    }
}

#[test]
fn the_model_as_guidance_times_the_inference_and_is_skipped_by_classical_planners() {
    let (_, q) = fixtures().remove(12);
    let kind = PlannerKind::ConvexNeuralRrtStar;
    let model = Guidance::Model(predictor());
    let options = PlanOptions::paper(1);
    let plan = q.map.plan(kind, &q.query, model, &options).unwrap();
    let s = &plan.solution;
    assert!(
        s.inference
            .is_some_and(|d| d > std::time::Duration::ZERO && d <= s.elapsed)
    );
    // What it planned with comes back: the model's prediction, its waypoint region and the
    // corners that region selects.
    let prediction = plan.prediction.as_ref().unwrap();
    let region = prediction.mask(cnrrt::MaskKind::Waypoint, options.threshold);
    assert_eq!(plan.mask.as_ref(), Some(&region));
    let parts = plan.partition.as_ref().unwrap();
    assert!(
        parts
            .predicted
            .iter()
            .all(|p| region.get(p.y as usize, p.x as usize) == Some(true))
    );
    // The same prediction given, the same plan.
    let again = with_prediction(&q, kind, prediction, &options).unwrap();
    assert_eq!(again.path, s.path);
    let r = q.plan(PlannerKind::RrtStar, model, &options);
    assert!(r.inference.is_none());
    let direct = q.paper(PlannerKind::RrtStar, None, 1);
    assert_eq!(r.path, direct.path);
}

#[test]
fn noise_is_seeded_and_deleting_everything_leaves_a_working_planner() {
    let (_, q) = fixtures().remove(15);
    let prediction = predict(&q);
    let kind = PlannerKind::ConvexNeuralRrtStar;
    let clean = with_prediction(&q, kind, &prediction, &PlanOptions::paper(4)).unwrap();
    for noise in [
        Noise::Shift { sigma: 2.0 },
        Noise::Shift { sigma: 4.0 },
        Noise::Delete { fraction: 0.3 },
        Noise::Delete { fraction: 0.6 },
    ] {
        let options = PlanOptions {
            noise,
            ..PlanOptions::paper(4)
        };
        let a = with_prediction(&q, kind, &prediction, &options).unwrap();
        let b = with_prediction(&q, kind, &prediction, &options).unwrap();
        assert_eq!(a.path, b.path, "{noise:?} is not seeded");
        if a.is_success() {
            assert!(reference::is_valid_path_brute_force(q.planning(), &a.path));
        }
    }
    // With every predicted corner deleted the sampler falls back to the other sets: a valid
    // path or a clean failure, and the rescue (uniform samples after 100 idle iterations)
    // then finds a path, given the budget a uniform sampler needs on a hard map (1 000
    // iterations leave uniform RRT* at about half of them, docs/results/neural-quality.md).
    let none = PlanOptions {
        noise: Noise::Delete { fraction: 1.0 },
        ..PlanOptions::paper(4)
    };
    let s = with_prediction(&q, kind, &prediction, &none).unwrap();
    assert!(if s.is_success() {
        reference::is_valid_path_brute_force(q.planning(), &s.path)
    } else {
        s.path.is_empty()
    });
    let rescued = PlanOptions {
        sampler: Some(cnrrt::SamplerOptions {
            rescue_after: Some(100),
            rescue_share: 0.6,
            ..cnrrt::SamplerOptions::default()
        }),
        config: Some(cnrrt::core::RrtStarConfig {
            max_iterations: 20_000,
            ..cnrrt::core::RrtStarConfig::paper_convex_neural()
        }),
        ..none.clone()
    };
    let s = with_prediction(&q, kind, &prediction, &rescued).unwrap();
    assert!(s.is_success() && reference::is_valid_path_brute_force(q.planning(), &s.path));
    assert!(
        clean.path.is_empty() || reference::is_valid_path_brute_force(q.planning(), &clean.path)
    );
    let bad = PlanOptions {
        noise: Noise::Delete { fraction: 2.0 },
        ..PlanOptions::paper(4)
    };
    assert!(matches!(
        with_prediction(&q, kind, &prediction, &bad),
        Err(PlanError::Noise(_))
    ));
}

#[test]
fn a_missing_model_says_where_it_looked() {
    let missing = Path::new("/nonexistent/guidance.onnx");
    let e = cnrrt::load_predictor(Some(missing)).unwrap_err();
    assert!(matches!(e, PlanError::ModelNotFound(_)));
    let message = e.to_string();
    assert!(
        message.contains("/nonexistent/guidance.onnx") && message.contains("CNRRT_MODEL"),
        "{message}"
    );
    // Without an override the lookup ends at this checkout's fixtures.
    let found = cnrrt::models::find_model(None).unwrap();
    assert!(found.ends_with("fixtures/models/guidance.onnx"));
}

#[test]
fn a_learned_planner_without_a_prediction_is_a_clear_error() {
    let (_, q) = fixtures().remove(0);
    let kind = PlannerKind::NeuralRrtStar;
    let e = (q.map)
        .plan(kind, &q.query, Guidance::None, &PlanOptions::paper(0))
        .unwrap_err();
    assert!(matches!(
        e,
        PlanError::MissingPrediction(PlannerKind::NeuralRrtStar)
    ));
}

/// Neural Connect on every fixture: the joined region contains the first one, the model ran
/// between 1 and 5 times (once when the first region already joins the ends), the inference
/// times add up, and a joined region really does join start and goal: a breadth-first search
/// over its free cells, written here independently, finds the way.
#[test]
fn neural_connect_only_grows_the_region_and_joins_what_it_reports_joined() {
    use cnrrt::{MaskKind, NeuralConnect, neural_connect};
    let options = NeuralConnect::default();
    let mut extra_runs = 0;
    for (name, q) in fixtures() {
        let first = predict(&q);
        let (s, g) = (q.problem.start, q.problem.goal);
        let c = neural_connect(predictor(), q.planning(), &s, &g, first.clone(), &options).unwrap();
        assert!(
            (1..=options.runs).contains(&c.runs),
            "{name}: {} runs",
            c.runs
        );
        extra_runs += c.runs - 1;
        assert!(c.connected || c.runs == options.runs, "{name}");
        assert!(c.prediction.elapsed >= first.elapsed);
        let (before, after) = (
            first.mask(MaskKind::Path, options.threshold),
            c.prediction.mask(MaskKind::Path, options.threshold),
        );
        assert!(
            before
                .cells()
                .all(|(r, col)| after.get(r, col) == Some(true)),
            "{name}"
        );
        if c.connected {
            let (w, h) = (q.planning().width(), q.planning().height());
            let inside = |r: usize, col: usize| {
                after.get(r, col) == Some(true) && q.planning().get(r, col) == Some(false)
            };
            let close = |r: usize, col: usize, p: &Point| {
                (col as f64 - p.x).hypot(r as f64 - p.y) <= options.reach
            };
            let mut seen = vec![false; w * h];
            let mut queue: Vec<(usize, usize)> = (0..h)
                .flat_map(|r| (0..w).map(move |col| (r, col)))
                .filter(|&(r, col)| inside(r, col) && close(r, col, &s))
                .collect();
            for &(r, col) in &queue {
                seen[r * w + col] = true;
            }
            let mut joined = false;
            while let Some((r, col)) = queue.pop() {
                joined |= close(r, col, &g);
                for (dr, dc) in [
                    (-1i64, -1i64),
                    (-1, 0),
                    (-1, 1),
                    (0, -1),
                    (0, 1),
                    (1, -1),
                    (1, 0),
                    (1, 1),
                ] {
                    let (rr, cc) = (r as i64 + dr, col as i64 + dc);
                    if rr < 0 || cc < 0 || rr >= h as i64 || cc >= w as i64 {
                        continue;
                    }
                    let (rr, cc) = (rr as usize, cc as usize);
                    if inside(rr, cc) && !seen[rr * w + cc] {
                        seen[rr * w + cc] = true;
                        queue.push((rr, cc));
                    }
                }
            }
            assert!(
                joined,
                "{name}: reported joined but the search finds no way"
            );
        }
    }
    // The shipped model leaves some fixture regions disconnected, so the extra runs happen.
    assert!(
        extra_runs > 0,
        "Neural Connect never ran the model again: the test shows nothing"
    );
}

//! The conformance harness: every RRT*-family planner on every fixture map, each run checked
//! with tools independent of the planner (the validity rule of docs/conventions.md by brute
//! force, the metrics recomputed, the trace's monotonicity, determinism).
use cnrrt::Query;
use cnrrt::core::{Point, Solution, path_length, path_smoothness};
use cnrrt::grid::{Mask, OccupancyGrid, reference};
use cnrrt::{Guidance, PlanOptions, PlannerKind, PreparedMap};

mod common;
use common::{Case, fixture_cases};
use std::collections::VecDeque;

fn queries() -> Vec<(String, Case)> {
    fixture_cases()
}

/// A stand-in prediction until the trained models exist: a band of radius 3 around a
/// breadth-first grid path from start to goal (4-connected, so it follows free cells).
fn band_mask(q: &Case) -> Mask {
    let g = q.map.planning();
    let (w, h) = (g.width(), g.height());
    let cell = |p: &Point| (p.y as usize, p.x as usize);
    let (s, t) = (cell(&q.problem.start), cell(&q.problem.goal));
    let mut prev = vec![usize::MAX; w * h];
    let mut queue = VecDeque::from([s]);
    prev[s.0 * w + s.1] = s.0 * w + s.1;
    while let Some((r, c)) = queue.pop_front() {
        if (r, c) == t {
            break;
        }
        let next = [
            (r.wrapping_sub(1), c),
            (r + 1, c),
            (r, c.wrapping_sub(1)),
            (r, c + 1),
        ];
        for (rr, cc) in next {
            if rr < h && cc < w && g.get(rr, cc) == Some(false) && prev[rr * w + cc] == usize::MAX {
                prev[rr * w + cc] = r * w + c;
                queue.push_back((rr, cc));
            }
        }
    }
    let mut on_path = vec![false; w * h];
    let mut i = t.0 * w + t.1;
    assert_ne!(prev[i], usize::MAX, "fixture goal unreachable");
    while prev[i] != i {
        on_path[i] = true;
        i = prev[i];
    }
    Mask::from_fn(w, h, |r, c| {
        (r.saturating_sub(3)..(r + 4).min(h))
            .any(|rr| (c.saturating_sub(3)..(c + 4).min(w)).any(|cc| on_path[rr * w + cc]))
    })
    .unwrap()
}

fn check(name: &str, q: &Case, s: &Solution) {
    assert_eq!(s.cost_trace.len(), s.iterations, "{name}");
    assert!(
        s.cost_trace.windows(2).all(|w| w[1] <= w[0]),
        "{name}: trace increases"
    );
    if !s.is_success() {
        assert!(s.path.is_empty() && s.length.is_infinite(), "{name}");
        return;
    }
    let p = &s.path;
    assert_eq!(p.first(), Some(&q.problem.start), "{name}: first point");
    assert_eq!(p.last(), Some(&q.problem.goal), "{name}: last point");
    assert!(
        reference::is_valid_path_brute_force(q.map.planning(), p),
        "{name}: invalid segment"
    );
    assert_eq!(s.length, path_length(p), "{name}");
    assert_eq!(s.smoothness, path_smoothness(p), "{name}");
    assert!(s.length >= q.problem.straight_line_distance(), "{name}");
    let last = *s.cost_trace.last().unwrap();
    assert!(
        (last - s.length).abs() <= 1e-9 * s.length,
        "{name}: trace {last} vs length {}",
        s.length
    );
}

#[test]
fn every_planner_on_every_fixture_map_obeys_the_contract() {
    let kinds = [
        PlannerKind::RrtStar,
        PlannerKind::InformedRrtStar,
        PlannerKind::NeuralRrtStar,
        PlannerKind::NeuralInformedRrtStar,
        PlannerKind::ConvexNeuralRrtStar,
    ];
    let mut solved = [0usize; 5];
    let queries = queries();
    for (map, q) in &queries {
        let mask = band_mask(q);
        for (k, kind) in kinds.into_iter().enumerate() {
            let name = format!("{kind} on {map}");
            let a = q.paper(kind, Some(&mask), 11);
            check(&name, q, &a);
            let b = q.paper(kind, Some(&mask), 11);
            assert_eq!(a.path, b.path, "{name}: same seed, different path");
            assert_eq!(a.cost_trace, b.cost_trace, "{name}");
            solved[k] += usize::from(a.is_success());
        }
    }
    // The guided planners must solve every fixture with the stand-in prediction; the
    // unguided ones most of them within the paper's 1000 iterations.
    let n = queries.len();
    assert!(
        solved[2..].iter().all(|&s| s == n),
        "guided successes {solved:?} of {n}"
    );
    assert!(
        solved[..2].iter().all(|&s| s * 10 >= n * 7),
        "unguided successes {solved:?} of {n}"
    );
}

#[test]
fn lta_star_through_the_facade_is_valid_and_bends_only_at_corners() {
    for (map, q) in queries() {
        let s = q.paper(PlannerKind::LtaStar, None, 0);
        assert!(s.is_success(), "{map}");
        let mut as_traced = s.clone();
        as_traced.cost_trace = vec![s.length; s.iterations.max(1)];
        as_traced.iterations = as_traced.cost_trace.len();
        check(&format!("lta-star on {map}"), &q, &as_traced);
        // Every intermediate waypoint is a convex corner of the planning grid.
        let corners = cnrrt::corners::convex_corners(q.map.planning());
        for w in &s.path[1..s.path.len() - 1] {
            assert!(corners.iter().any(|c| c.point() == *w), "{map}: {w:?}");
        }
    }
}

#[test]
fn learned_planners_without_a_prediction_are_typed_errors() {
    let (_, q) = queries().remove(0);
    let options = PlanOptions::paper(1);
    let err = (q.map)
        .plan(
            PlannerKind::NeuralRrtStar,
            &q.query,
            Guidance::None,
            &options,
        )
        .unwrap_err();
    assert!(err.to_string().contains("predicted region"), "{err}");
    let small = Mask::from_fn(10, 10, |_, _| true).unwrap();
    let guidance = Guidance::Mask(&small);
    let err = (q.map)
        .plan(
            PlannerKind::ConvexNeuralRrtStar,
            &q.query,
            guidance,
            &options,
        )
        .unwrap_err();
    assert!(err.to_string().contains("10x10"), "{err}");
    assert!("rrt".parse::<PlannerKind>().is_err());
    let _ = OccupancyGrid::new(1, 1);
}

#[test]
fn planners_are_send_and_sync_and_plan_identically_from_several_threads() {
    fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<cnrrt::core::RrtStar>();
    assert_send_sync::<cnrrt::core::ConvexHybrid>();
    assert_send_sync::<cnrrt::core::NeuralInformed>();
    assert_send_sync::<PreparedMap>();
    assert_send_sync::<Query>();
    assert_send_sync::<Mask>();
    let (_, q) = queries().remove(12);
    let mask = band_mask(&q);
    let kinds = [
        PlannerKind::RrtStar,
        PlannerKind::ConvexNeuralRrtStar,
        PlannerKind::LtaStar,
    ];
    let alone: Vec<Vec<Point>> = kinds
        .iter()
        .map(|&k| q.paper(k, Some(&mask), 5).path)
        .collect();
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..4)
            .map(|_| {
                scope.spawn(|| {
                    kinds
                        .iter()
                        .map(|&k| q.paper(k, Some(&mask), 5).path)
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        for h in handles {
            assert_eq!(h.join().unwrap(), alone);
        }
    });
}

/// With the path-region rescue on from the first iteration, all of it and `neural_alpha` 1,
/// every sample before the first path is a cell of the region (or the goal, by the goal
/// bias): the tree stays inside the band holding start and goal. The uniform rescue, with
/// the same seed, leaves it.
#[test]
fn the_path_region_rescue_samples_the_region_it_is_given() {
    use cnrrt::{RescueRegion, SamplerOptions};
    let raw = OccupancyGrid::from_fn(80, 60, |r, c| {
        (20..60).contains(&c) && (10..25).contains(&r)
    })
    .unwrap();
    let q = Case::new(raw, 1.0, Point::new(5.0, 40.0), Point::new(75.0, 40.0));
    let band = Mask::from_fn(80, 60, |r, _| (38..43).contains(&r)).unwrap();
    let kind = PlannerKind::ConvexNeuralRrtStar;
    let mut config = kind.paper_config();
    config.stop_at_first_solution = true;
    config.record_tree = true;
    let tree_rows = |region| {
        let options = SamplerOptions {
            rescue_after: Some(0),
            rescue_share: 1.0,
            neural_alpha: 1.0,
            rescue_region: region,
            ..SamplerOptions::default()
        };
        let options = PlanOptions {
            config: Some(config.clone()),
            sampler: Some(options),
            ..PlanOptions::paper(3)
        };
        let guidance = Guidance::Mask(&band);
        let s = q
            .map
            .plan(kind, &q.query, guidance, &options)
            .unwrap()
            .solution;
        assert!(s.is_success());
        assert!(reference::is_valid_path_brute_force(
            q.map.planning(),
            &s.path
        ));
        let ys: Vec<f64> = s.tree.iter().flat_map(|[a, b]| [a.y, b.y]).collect();
        (
            ys.iter().cloned().fold(f64::INFINITY, f64::min),
            ys.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
        )
    };
    let (lo, hi) = tree_rows(RescueRegion::PathRegion);
    assert!(lo >= 38.0 && hi <= 42.0, "tree rows {lo}..{hi}");
    let (lo, hi) = tree_rows(RescueRegion::Uniform);
    assert!(
        lo < 38.0 || hi > 42.0,
        "uniform samples stayed in the band: {lo}..{hi}"
    );
}

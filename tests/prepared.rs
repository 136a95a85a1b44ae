//! The prepared map: one map answers many queries exactly as a map prepared afresh for each
//! query would, from one thread or several, and every plan returns what it planned with.
use cnrrt::Query;
use cnrrt::core::{Point, Solution};
use cnrrt::corners::{convex_corners, partition_corners};
use cnrrt::grid::generate::{Density, GeneratorOptions, generate_map, sample_pairs};
use cnrrt::grid::{Mask, OccupancyGrid, reference};
use cnrrt::lta::VisibilityGraph;
use cnrrt::{Guidance, PlanOptions, PlannerKind, PreparedMap, Profile};

/// A generated map (seeds far from every committed set) and some queries on it.
fn map_and_queries(density: Density, seed: u64, pairs: usize) -> (OccupancyGrid, f64, Vec<Query>) {
    let options = GeneratorOptions::default();
    let m = generate_map(density, seed, &options).unwrap();
    let mut queries = vec![Query::new(m.start, m.goal)];
    let mut rng = cnrrt::core::SeededRng::new(seed ^ 0x5eed);
    let more = sample_pairs(&m.planning, pairs - 1, &options, &mut rng);
    queries.extend(more.into_iter().map(|(s, g)| Query::new(s, g)));
    (m.raw, m.margin, queries)
}

/// A band of radius 4 around LTA*'s path: an oracle region for the learned planners.
fn oracle(map: &PreparedMap, query: &Query) -> Mask {
    let path = lta(map, query).path;
    let g = map.planning();
    Mask::from_fn(g.width(), g.height(), |r, c| {
        path.windows(2).any(|w| {
            let (a, b) = (w[0], w[1]);
            let p = Point::new(c as f64, r as f64);
            let ab = b - a;
            let t = ((p - a).dot(&ab) / ab.dot(&ab).max(1e-12)).clamp(0.0, 1.0);
            (a + ab * t - p).norm() <= 4.0
        })
    })
    .unwrap()
}

fn lta(map: &PreparedMap, query: &Query) -> Solution {
    let options = PlanOptions::default();
    let plan = map.plan(PlannerKind::LtaStar, query, Guidance::None, &options);
    plan.unwrap().solution
}

/// Everything but the times, which differ from run to run.
fn same(a: &Solution, b: &Solution) -> bool {
    a.path == b.path && a.iterations == b.iterations && a.cost_trace == b.cost_trace
}

#[test]
fn one_prepared_map_answers_like_a_fresh_map_per_query() {
    let mut compared = 0;
    for (i, density) in Density::ALL.into_iter().enumerate() {
        let (raw, margin, queries) = map_and_queries(density, 71_000 + i as u64, 4);
        let shared = PreparedMap::new(raw.clone(), margin).unwrap();
        for (j, query) in queries.iter().enumerate() {
            let fresh = PreparedMap::new(raw.clone(), margin).unwrap();
            let mask = oracle(&fresh, query);
            for kind in PlannerKind::ALL {
                for profile in Profile::ALL {
                    let options = PlanOptions::with_profile(profile, j as u64);
                    let run = |map: &PreparedMap| {
                        let plan = map.plan(kind, query, Guidance::Mask(&mask), &options);
                        plan.unwrap().solution
                    };
                    let (a, b) = (run(&shared), run(&fresh));
                    assert!(same(&a, &b), "{kind} {profile} on {density} query {j}");
                    if a.is_success() {
                        let valid = reference::is_valid_path_brute_force(
                            &raw.inflate(margin).unwrap(),
                            &a.path,
                        );
                        assert!(valid, "{kind} {profile}: invalid path");
                    }
                    compared += 1;
                }
            }
        }
    }
    assert_eq!(compared, 3 * 4 * 6 * 2);
}

#[test]
fn lta_star_on_a_prepared_map_is_the_visibility_graph_optimum() {
    for (i, density) in Density::ALL.into_iter().enumerate() {
        let (raw, margin, queries) = map_and_queries(density, 72_000 + i as u64, 6);
        let map = PreparedMap::new(raw, margin).unwrap();
        for query in &queries {
            let problem = map.problem(query).unwrap();
            let full = VisibilityGraph::new(map.planning(), &problem)
                .unwrap()
                .shortest_path();
            let s = lta(&map, query);
            assert_eq!(s.is_success(), full.solution.is_success(), "{density}");
            if s.is_success() && !full.grid_fallback {
                let (a, b) = (s.length, full.solution.length);
                assert!((a - b).abs() <= 1e-9 * b.max(1.0), "{density}: {a} vs {b}");
            }
        }
    }
}

#[test]
fn a_prepared_map_serves_several_threads_with_the_same_answers() {
    let (raw, margin, queries) = map_and_queries(Density::Hard, 73_000, 8);
    let map = PreparedMap::new(raw, margin).unwrap();
    let masks: Vec<Mask> = queries.iter().map(|q| oracle(&map, q)).collect();
    let all = |offset: usize| -> Vec<Vec<Point>> {
        let mut paths = Vec::new();
        for (k, query) in queries
            .iter()
            .enumerate()
            .cycle()
            .skip(offset)
            .take(queries.len())
        {
            for kind in PlannerKind::ALL {
                let options = PlanOptions::practical(k as u64);
                let plan = map
                    .plan(kind, query, Guidance::Mask(&masks[k]), &options)
                    .unwrap();
                paths.push((k, plan.solution.path));
            }
        }
        paths.sort_by_key(|(k, _)| *k);
        paths.into_iter().map(|(_, p)| p).collect()
    };
    let alone = all(0);
    std::thread::scope(|scope| {
        // Each thread takes the queries in another order, so they meet on the map.
        let handles: Vec<_> = (0..4).map(|t| scope.spawn(move || all(t))).collect();
        for h in handles {
            assert_eq!(h.join().unwrap(), alone);
        }
    });
}

#[test]
fn a_plan_returns_the_region_and_the_corner_sets_it_sampled() {
    let (raw, margin, queries) = map_and_queries(Density::Medium, 74_000, 3);
    let map = PreparedMap::new(raw, margin).unwrap();
    // Independent of the prepared map: corners extracted afresh from a fresh inflation.
    let planning = map.raw().inflate(margin).unwrap();
    assert_eq!(&planning, map.planning());
    let corners = convex_corners(&planning);
    assert_eq!(map.corners(), corners.as_slice());
    for query in &queries {
        let mask = oracle(&map, query);
        let kind = PlannerKind::ConvexNeuralRrtStar;
        let plan = map
            .plan(kind, query, Guidance::Mask(&mask), &PlanOptions::paper(2))
            .unwrap();
        assert_eq!(plan.mask.as_ref(), Some(&mask));
        let problem = map.problem(query).unwrap();
        let expected =
            partition_corners(&corners, |c| mask.get(c.row, c.col) == Some(true), &problem);
        let got = plan.partition.as_ref().unwrap();
        assert_eq!(got.predicted, expected.predicted);
        assert_eq!(got.inside, expected.inside);
        assert_eq!(got.outside, expected.outside);
        assert_eq!(got.hull.vertices(), expected.hull.vertices());
        assert_eq!(plan.config, Some(kind.paper_config()));
        // LTA* uses no RRT* settings and no region; Neural RRT* no corner sets.
        let exact = map
            .plan(
                PlannerKind::LtaStar,
                query,
                Guidance::Mask(&mask),
                &PlanOptions::paper(2),
            )
            .unwrap();
        assert!(exact.config.is_none() && exact.mask.is_none() && exact.partition.is_none());
        let neural = map
            .plan(
                PlannerKind::NeuralRrtStar,
                query,
                Guidance::Mask(&mask),
                &PlanOptions::paper(2),
            )
            .unwrap();
        assert!(neural.partition.is_none() && neural.mask.is_some());
    }
}

#[test]
fn a_light_preparation_answers_as_a_full_one() {
    use cnrrt::Preparation;
    for (i, density) in Density::ALL.into_iter().enumerate() {
        let (raw, margin, queries) = map_and_queries(density, 75_000 + i as u64, 4);
        let full = PreparedMap::new(raw.clone(), margin).unwrap();
        let light = PreparedMap::with_preparation(raw, margin, Preparation::Light).unwrap();
        assert_eq!(light.corners(), full.corners());
        assert!(light.lta().edge_count() == 0 && full.lta().edge_count() > 0);
        for (j, query) in queries.iter().enumerate() {
            let mask = oracle(&full, query);
            for kind in PlannerKind::ALL {
                let options = PlanOptions::practical(j as u64);
                let run = |map: &PreparedMap| {
                    let plan = map.plan(kind, query, Guidance::Mask(&mask), &options);
                    plan.unwrap().solution
                };
                let (a, b) = (run(&full), run(&light));
                if kind == PlannerKind::LtaStar {
                    // Two engines, one optimum (a tie may pick another path of its length).
                    assert_eq!(a.is_success(), b.is_success());
                    assert!(
                        (a.length - b.length).abs() <= 1e-9 * a.length.max(1.0) || !a.is_success()
                    );
                } else {
                    // The same corners and grid: the samplers see the same sets.
                    assert_eq!(a.path, b.path, "{kind} on {density} query {j}");
                }
            }
        }
    }
}

//! `PreparedLta::search` against the full visibility graph (the independent reference) and
//! against one-shot LTA* for the grid fallback, on many queries per prepared map.
mod common;

use cnrrt_core::{Point, Problem, SeededRng};
use cnrrt_grid::families::{Family, generate_family_map};
use cnrrt_grid::generate::{Density, GeneratorOptions, generate_map, sample_pairs};
use cnrrt_grid::{OccupancyGrid, Regions};
use cnrrt_lta::{LtaSolution, PreparedLta, VisibilityGraph, lta_star_with_corners};
use common::{check, fixture_problems, generated_maps};
use proptest::prelude::*;

/// Checks one prepared answer: the graph's optimum (or, when the corners do not connect the
/// ends, exactly one-shot LTA*'s grid fallback); returns the answer.
fn compare(map: &PreparedLta, problem: &Problem, what: &str) -> LtaSolution {
    let grid = map.grid();
    let prepared = map.search(problem).unwrap();
    let full = VisibilityGraph::with_corners(grid, map.corners(), problem)
        .unwrap()
        .shortest_path();
    check(grid, problem, &prepared, &full, what);
    let one_shot = lta_star_with_corners(grid, map.corners(), problem).unwrap();
    assert_eq!(prepared.grid_fallback, one_shot.grid_fallback, "{what}");
    assert_eq!(
        prepared.solution.is_success(),
        one_shot.solution.is_success(),
        "{what}"
    );
    assert_eq!(prepared.corners, one_shot.corners, "{what}");
    if prepared.grid_fallback {
        assert_eq!(prepared.solution.path, one_shot.solution.path, "{what}");
    }
    prepared
}

/// Queries on `grid`: `pairs`, a corner as start and as goal, free cell centres anywhere
/// (maybe unreachable), and points off the cell centres.
fn queries(grid: &OccupancyGrid, pairs: Vec<(Point, Point)>, rng: &mut SeededRng) -> Vec<Problem> {
    let free: Vec<(usize, usize)> = (0..grid.height())
        .flat_map(|r| (0..grid.width()).map(move |c| (r, c)))
        .filter(|&(r, c)| grid.get(r, c) == Some(false))
        .collect();
    let mut out: Vec<(Point, Point)> = pairs;
    let corners = cnrrt_corners::convex_corners(grid);
    if let (Some(a), Some(b)) = (corners.first(), corners.last())
        && let Some(&(s, g)) = out.first()
    {
        out.push((a.point(), g));
        out.push((s, b.point()));
    }
    if free.is_empty() {
        return Vec::new();
    }
    let centre = |i: usize| {
        let (r, c) = free[i];
        OccupancyGrid::cell_center(r, c)
    };
    for _ in 0..4 {
        out.push((centre(rng.index(free.len())), centre(rng.index(free.len()))));
    }
    // Off-centre points stay inside their (free) cell: valid, but not on the lattice.
    let jitter = |rng: &mut SeededRng, p: Point| {
        Point::new(
            p.x + rng.uniform(-0.49, 0.49),
            p.y + rng.uniform(-0.49, 0.49),
        )
    };
    for _ in 0..3 {
        let (a, b) = (centre(rng.index(free.len())), centre(rng.index(free.len())));
        out.push((jitter(rng, a), jitter(rng, b)));
    }
    out.into_iter()
        .map(|(s, g)| Problem::new(s, g, grid.bounds()).unwrap())
        .collect()
}

#[test]
fn prepared_search_equals_the_full_graph_on_every_fixture() {
    for (name, grid, problem) in fixture_problems() {
        let map = PreparedLta::new(grid);
        let s = compare(&map, &problem, &name);
        assert!(s.solution.is_success(), "{name}");
    }
}

/// Generated maps of every density and margin (seeds not used by tests/lta.rs), one
/// prepared map each answering all its queries.
#[test]
fn prepared_search_equals_the_full_graph_on_generated_maps() {
    let mut problems = 0;
    for (density, margin, seed, opts, generated) in generated_maps(500..508) {
        let mut rng = SeededRng::new(seed);
        let pairs = sample_pairs(&generated.planning, 8, &opts, &mut rng);
        let problems_here = queries(&generated.planning, pairs, &mut rng);
        let map = PreparedLta::new(generated.planning);
        let regions = Regions::new(map.grid());
        for problem in &problems_here {
            let what = format!(
                "{density} margin {margin} seed {seed} {:?}->{:?}",
                problem.start, problem.goal
            );
            let s = compare(&map, problem, &what);
            let cell = |p: &Point| map.grid().cell_of(p).unwrap();
            let reachable = regions.connected(cell(&problem.start), cell(&problem.goal));
            // Reachable exactly when the regions are connected (the validity rule).
            assert_eq!(s.solution.is_success(), reachable, "{what}");
            problems += 1;
        }
    }
    assert!(problems >= 1000, "only {problems} problems");
}

/// The map families (thin walls, mazes, curved obstacles, rooms): shapes unlike the
/// polygons, where a corner model is easiest to get wrong.
#[test]
fn prepared_search_equals_the_full_graph_on_map_families() {
    let mut problems = 0;
    for family in Family::SYNTHETIC {
        for seed in 700..704u64 {
            let opts = GeneratorOptions {
                width: 128,
                height: 128,
                margin: 1.0,
                min_distance: 30.0,
                reject_visible: false,
            };
            let Ok(generated) = generate_family_map(family, seed, &opts) else {
                continue;
            };
            let mut rng = SeededRng::new(seed);
            let mut pairs = sample_pairs(&generated.planning, 8, &opts, &mut rng);
            pairs.push((generated.start, generated.goal));
            let problems_here = queries(&generated.planning, pairs, &mut rng);
            let map = PreparedLta::new(generated.planning);
            for problem in &problems_here {
                let what = format!(
                    "{family} seed {seed} {:?}->{:?}",
                    problem.start, problem.goal
                );
                compare(&map, problem, &what);
                problems += 1;
            }
        }
    }
    assert!(problems >= 150, "only {problems} problems");
}

#[test]
fn prepared_edge_cases_match_one_shot_lta_star() {
    let grid = OccupancyGrid::from_fn(20, 12, |r, c| c == 10 && r < 9).unwrap();
    let map = PreparedLta::new(grid.clone());
    let b = grid.bounds();
    let problem = |s: (f64, f64), g: (f64, f64)| {
        Problem::new(Point::new(s.0, s.1), Point::new(g.0, g.1), b).unwrap()
    };
    // Start equal to goal.
    let same = problem((2.0, 2.0), (2.0, 2.0));
    let s = compare(&map, &same, "same");
    assert_eq!(s.solution.path, vec![same.start, same.goal]);
    // Mutually visible: the straight segment.
    let vis = problem((2.0, 2.0), (8.0, 8.0));
    assert_eq!(
        compare(&map, &vis, "visible").solution.path,
        vec![vis.start, vis.goal]
    );
    // Around the wall's end, from and to the corners themselves.
    let around = problem((9.0, 9.0), (11.0, 9.0));
    assert_eq!(
        compare(&map, &around, "corner to corner").solution.length,
        2.0
    );
    let around = problem((5.0, 2.0), (15.0, 2.0));
    assert_eq!(
        compare(&map, &around, "around").waypoints(),
        &[Point::new(9.0, 9.0), Point::new(11.0, 9.0)]
    );
    // Unreachable: a sealed wall.
    let sealed = PreparedLta::new(OccupancyGrid::from_fn(20, 12, |_, c| c == 10).unwrap());
    let s = compare(&sealed, &problem((5.0, 2.0), (15.0, 2.0)), "sealed");
    assert!(!s.solution.is_success() && s.solution.length.is_infinite());
    // A bent corridor one cell wide has no convex corner: the grid fallback.
    let corridor = OccupancyGrid::from_ascii("#####\n#...#\n###.#\n###.#\n#####").unwrap();
    let corridor = PreparedLta::new(corridor);
    assert!(corridor.corners().is_empty());
    let p = Problem::new(
        Point::new(1.0, 1.0),
        Point::new(3.0, 3.0),
        corridor.grid().bounds(),
    )
    .unwrap();
    let s = compare(&corridor, &p, "corridor");
    assert!(s.grid_fallback);
    assert_eq!(s.solution.path, vec![p.start, Point::new(3.0, 1.0), p.goal]);
    // Start inside an obstacle, or outside the map: typed errors, as for lta_star.
    let bad = problem((10.0, 2.0), (15.0, 2.0));
    assert!(map.search(&bad).unwrap_err().to_string().contains("start"));
    let wide = cnrrt_core::Bounds::new(Point::new(-5.0, -5.0), Point::new(40.0, 40.0)).unwrap();
    let outside = Problem::new(Point::new(2.0, 2.0), Point::new(30.0, 2.0), wide).unwrap();
    assert!(
        map.search(&outside)
            .unwrap_err()
            .to_string()
            .contains("goal")
    );
    // An empty map: no corners, every pair in sight.
    let empty = PreparedLta::new(OccupancyGrid::new(6, 6).unwrap());
    let p = Problem::new(
        Point::new(0.0, 0.0),
        Point::new(5.0, 5.0),
        empty.grid().bounds(),
    )
    .unwrap();
    assert_eq!(compare(&empty, &p, "empty").solution.length, 50f64.sqrt());
}

/// Walls whose only openings are doors one or two cells wide (no convex corner in them, so
/// the grid fallback answers) or a diagonal leak (cells touching at a corner only: no valid
/// path, though an 8-connected fill gets through): the prepared search answers exactly as
/// one-shot LTA* does.
#[test]
fn doors_without_corners_take_the_same_grid_fallback() {
    let mut rng = SeededRng::new(31);
    let mut fallbacks = 0;
    for case in 0..40 {
        let (w, h) = (24, 16);
        let wall = 8 + rng.index(8);
        let door = 1 + rng.index(h - 3);
        let width = 1 + rng.index(2);
        let leak = case % 5 == 4;
        let block = (rng.index(h - 4), rng.index(wall.saturating_sub(3).max(1)));
        let grid = OccupancyGrid::from_fn(w, h, |r, c| {
            let in_wall = if leak {
                // A diagonal wall: free cells on its two sides meet only at corners.
                c == wall + r % 2 && !(r == door && c == wall)
            } else {
                (wall..wall + 2).contains(&c) && !(door..door + width).contains(&r)
            };
            in_wall || ((block.0..block.0 + 3).contains(&r) && (block.1..block.1 + 2).contains(&c))
        })
        .unwrap();
        let map = PreparedLta::new(grid);
        let side = |rng: &mut SeededRng, lo: usize, hi: usize| loop {
            let (r, c) = (rng.index(h), lo + rng.index(hi - lo));
            if map.grid().get(r, c) == Some(false) {
                return OccupancyGrid::cell_center(r, c);
            }
        };
        for _ in 0..4 {
            let (s, g) = (side(&mut rng, 0, wall), side(&mut rng, wall + 2, w));
            let problem = Problem::new(s, g, map.grid().bounds()).unwrap();
            let answer = compare(&map, &problem, &format!("case {case} {s:?}->{g:?}"));
            fallbacks += usize::from(answer.grid_fallback);
        }
    }
    assert!(fallbacks >= 40, "only {fallbacks} fallbacks");
}

/// One prepared map, queried from several threads at once, answers exactly as it does from
/// one thread (each query has its own buffers; the map itself is only read).
#[test]
fn one_prepared_map_answers_from_several_threads() {
    let opts = GeneratorOptions {
        width: 128,
        height: 128,
        margin: 2.0,
        min_distance: 30.0,
        reject_visible: false,
    };
    let generated = generate_map(Density::Hard, 900, &opts).unwrap();
    let mut rng = SeededRng::new(900);
    let pairs = sample_pairs(&generated.planning, 24, &opts, &mut rng);
    let problems = queries(&generated.planning, pairs, &mut rng);
    let map = PreparedLta::new(generated.planning);
    let key = |s: &LtaSolution| {
        (
            s.solution.path.clone(),
            s.solution.iterations,
            s.grid_fallback,
        )
    };
    let alone: Vec<_> = problems
        .iter()
        .map(|p| key(&map.search(p).unwrap()))
        .collect();
    let threads = 4;
    let together: Vec<Vec<_>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let (map, problems) = (&map, &problems);
                s.spawn(move || {
                    // Each thread walks the queries from a different place, twice.
                    let n = problems.len();
                    (0..2 * n)
                        .map(|k| (k + t * 7) % n)
                        .map(|i| (i, key(&map.search(&problems[i]).unwrap())))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap())
            .map(|v| {
                let mut by_query = vec![None; problems.len()];
                for (i, k) in v {
                    assert!(by_query[i].is_none() || by_query[i] == Some(k.clone()));
                    by_query[i] = Some(k);
                }
                by_query.into_iter().map(Option::unwrap).collect()
            })
            .collect()
    });
    for answers in &together {
        assert_eq!(answers, &alone);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Random rectangles on small maps, start and goal anywhere in free cells (off the
    /// centres too): the prepared search and the full graph agree.
    #[test]
    fn prepared_search_equals_the_full_graph_on_random_maps(
        w in 12usize..32,
        h in 12usize..32,
        rects in prop::collection::vec((0usize..32, 0usize..32, 1usize..6, 1usize..6), 0..10),
        ends in prop::collection::vec((0usize..1024, -0.49f64..0.49, -0.49f64..0.49), 8),
    ) {
        let grid = OccupancyGrid::from_fn(w, h, |r, c| {
            rects.iter().any(|&(r0, c0, dr, dc)| (r0..r0 + dr).contains(&r) && (c0..c0 + dc).contains(&c))
        }).unwrap();
        let free: Vec<(usize, usize)> = (0..h)
            .flat_map(|r| (0..w).map(move |c| (r, c)))
            .filter(|&(r, c)| grid.get(r, c) == Some(false))
            .collect();
        prop_assume!(!free.is_empty());
        let map = PreparedLta::new(grid);
        let point = |&(i, dx, dy): &(usize, f64, f64)| {
            let (r, c) = free[i % free.len()];
            let p = OccupancyGrid::cell_center(r, c);
            Point::new(p.x + dx, p.y + dy)
        };
        for pair in ends.chunks(2) {
            let problem = Problem::new(point(&pair[0]), point(&pair[1]), map.grid().bounds()).unwrap();
            compare(&map, &problem, &format!("{problem:?}"));
        }
    }
}

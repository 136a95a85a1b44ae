//! RRT* on the benchmark maps: the paper's 1000-iteration query, and how the time per
//! iteration grows with the tree (1k to 100k iterations).
use cnrrt::Query;
use cnrrt::core::Problem;
use cnrrt::core::{Point, RrtStar, RrtStarConfig, Uniform};
use cnrrt::grid::generate::Scenario;
use cnrrt::grid::io;
use cnrrt::grid::scenarios::load_scenarios;
use cnrrt::{PlannerKind, PreparedMap};
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::PathBuf;

/// The fixture's prepared map and its problem.
fn fixture(name: &str) -> (PreparedMap, Problem) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fixtures/maps");
    let scenarios: Vec<Scenario> = load_scenarios(dir.join("scenarios.json")).unwrap();
    let s = scenarios.iter().find(|s| s.map == name).unwrap();
    let raw = io::load_map(dir.join(&s.map)).unwrap();
    let map = PreparedMap::new(raw, s.margin).unwrap();
    let query = Query::new(
        Point::new(s.start[0], s.start[1]),
        Point::new(s.goal[0], s.goal[1]),
    );
    let problem = map.problem(&query).unwrap();
    (map, problem)
}

fn paper_query(c: &mut Criterion) {
    let (map, problem) = fixture("hard/map1.png");
    let planner = RrtStar::new(PlannerKind::RrtStar.paper_config()).unwrap();
    c.bench_function("rrt_star_1000_hard_map1", |b| {
        b.iter(|| {
            planner
                .plan(black_box(&problem), map.planning(), &Uniform, 3)
                .unwrap()
        })
    });
}

fn scaling(c: &mut Criterion) {
    let (map, problem) = fixture("hard/map1.png");
    let mut group = c.benchmark_group("rrt_star_iterations_hard_map1");
    group.sample_size(10);
    for n in [1_000usize, 10_000, 100_000] {
        group.throughput(Throughput::Elements(n as u64));
        for (label, shrinking) in [("fixed_radius", None), ("shrinking_radius", Some(40.0))] {
            let cfg = RrtStarConfig {
                max_iterations: n,
                shrinking_radius: shrinking,
                ..RrtStarConfig::paper()
            };
            let planner = RrtStar::new(cfg).unwrap();
            group.bench_with_input(BenchmarkId::new(label, n), &n, |b, _| {
                b.iter(|| {
                    planner
                        .plan(black_box(&problem), map.planning(), &Uniform, 3)
                        .unwrap()
                })
            });
        }
    }
    group.finish();
}

criterion_group!(planners, paper_query, scaling);
criterion_main!(planners);

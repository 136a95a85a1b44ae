//! RRT* on the benchmark maps: the paper's 1000-iteration query, and how the time per
//! iteration grows with the tree (1k to 100k iterations).
use cnrrt::core::{Point, RrtStar, RrtStarConfig, Uniform};
use cnrrt::corners::generate::Scenario;
use cnrrt::grid::io;
use cnrrt::{PlannerKind, Query};
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::PathBuf;

fn fixture(name: &str) -> Query {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fixtures/maps");
    let text = std::fs::read_to_string(dir.join("scenarios.json")).unwrap();
    let scenarios: Vec<Scenario> = serde_json::from_str(&text).unwrap();
    let s = scenarios.iter().find(|s| s.map == name).unwrap();
    let raw = io::load_map(dir.join(&s.map)).unwrap();
    Query::new(
        raw,
        s.margin,
        Point::new(s.start[0], s.start[1]),
        Point::new(s.goal[0], s.goal[1]),
    )
    .unwrap()
}

fn paper_query(c: &mut Criterion) {
    let q = fixture("hard/map1.png");
    let planner = RrtStar::new(PlannerKind::RrtStar.paper_config()).unwrap();
    c.bench_function("rrt_star_1000_hard_map1", |b| {
        b.iter(|| {
            planner
                .plan(black_box(&q.problem), &q.planning, &Uniform, 3)
                .unwrap()
        })
    });
}

fn scaling(c: &mut Criterion) {
    let q = fixture("hard/map1.png");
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
                        .plan(black_box(&q.problem), &q.planning, &Uniform, 3)
                        .unwrap()
                })
            });
        }
    }
    group.finish();
}

criterion_group!(planners, paper_query, scaling);
criterion_main!(planners);

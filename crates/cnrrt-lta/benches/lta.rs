//! LTA* on the 18 fixture problems, corner extraction included.
use cnrrt_core::{Point, Problem};
use cnrrt_corners::generate::Scenario;
use cnrrt_grid::{OccupancyGrid, io};
use cnrrt_lta::lta_star;
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::PathBuf;

fn problems() -> Vec<(String, OccupancyGrid, Problem)> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/maps");
    let text = std::fs::read_to_string(dir.join("scenarios.json")).unwrap();
    let scenarios: Vec<Scenario> = serde_json::from_str(&text).unwrap();
    scenarios
        .into_iter()
        .map(|s| {
            let grid = io::load_map(dir.join(&s.map))
                .unwrap()
                .inflate(s.margin)
                .unwrap();
            let p = Problem::new(
                Point::new(s.start[0], s.start[1]),
                Point::new(s.goal[0], s.goal[1]),
                grid.bounds(),
            )
            .unwrap();
            (s.map.replace(".png", ""), grid, p)
        })
        .collect()
}

fn benches(c: &mut Criterion) {
    let mut group = c.benchmark_group("lta_star_fixture");
    for (name, grid, problem) in problems() {
        group.bench_with_input(BenchmarkId::from_parameter(&name), &(), |b, _| {
            b.iter(|| lta_star(black_box(&grid), black_box(&problem)).unwrap())
        });
    }
    group.finish();
}

criterion_group!(lta, benches);
criterion_main!(lta);

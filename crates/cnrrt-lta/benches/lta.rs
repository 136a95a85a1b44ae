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

/// Moving AI street maps at 256, 512 and 1024 cells a side, margin 0: ten scenarios from the
/// longest buckets of each, one benchmark per map size (time per query = median / 10).
fn scaling(c: &mut Criterion) {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut group = c.benchmark_group("lta_star_movingai_10_queries");
    group.sample_size(10);
    for (name, size) in [
        ("Berlin_0_256", 256),
        ("Berlin_0_512", 512),
        ("Berlin_0_1024", 1024),
    ] {
        let Some(dir) = [root.join("fixtures/movingai")]
            .into_iter()
            .find(|d| d.join(format!("{name}.map")).exists())
        else {
            eprintln!("{name}: not on this machine, skipped");
            continue;
        };
        let grid = io::load_movingai_map(dir.join(format!("{name}.map"))).unwrap();
        let scen = io::load_scen(dir.join(format!("{name}.map.scen"))).unwrap();
        let top = scen.iter().map(|s| s.bucket).max().unwrap();
        let problems: Vec<Problem> = scen
            .iter()
            .filter(|s| s.bucket + 2 >= top)
            .step_by(7)
            .take(10)
            .map(|s| {
                let (a, b) = (
                    Point::new(s.start.0 as f64, s.start.1 as f64),
                    Point::new(s.goal.0 as f64, s.goal.1 as f64),
                );
                Problem::new(a, b, grid.bounds()).unwrap()
            })
            .collect();
        group.bench_with_input(BenchmarkId::from_parameter(size), &(), |b, _| {
            b.iter(|| {
                problems
                    .iter()
                    .map(|p| lta_star(black_box(&grid), p).unwrap().solution.length)
                    .sum::<f64>()
            })
        });
    }
    group.finish();
}

criterion_group!(lta, benches, scaling);
criterion_main!(lta);

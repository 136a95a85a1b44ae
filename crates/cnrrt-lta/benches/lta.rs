//! LTA* one-shot (`lta_star`, corner extraction included) against queries on a prepared map
//! (`PreparedLta::search`, preparation measured on its own), on the 18 fixture problems and
//! on Moving AI street maps of 256, 512 and 1024 cells a side.
//!
//! Per query: the `*_fixture` groups time one query each; the `*_movingai_queries` groups
//! time all of a map's queries together (divide by the count printed at the start).
use cnrrt_core::{Point, Problem};
use cnrrt_grid::generate::Scenario;
use cnrrt_grid::{OccupancyGrid, io};
use cnrrt_lta::{PreparedLta, lta_star};
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn problems() -> Vec<(String, OccupancyGrid, Problem)> {
    let dir = root().join("fixtures/maps");
    let scenarios: Vec<Scenario> =
        cnrrt_grid::scenarios::load_scenarios(dir.join("scenarios.json")).unwrap();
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

/// The Moving AI maps of the scaling groups, with their queries: scenarios from the longest
/// buckets of each (at most ten, every seventh; five on these maps), margin 0.
fn street_maps() -> Vec<(usize, OccupancyGrid, Vec<Problem>)> {
    let dir = root().join("fixtures/movingai");
    let mut out = Vec::new();
    for (name, size) in [
        ("Berlin_0_256", 256),
        ("Berlin_0_512", 512),
        ("Berlin_0_1024", 1024),
    ] {
        if !dir.join(format!("{name}.map")).exists() {
            eprintln!("{name}: not on this machine, skipped");
            continue;
        }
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
        eprintln!("{name}: {} queries per iteration", problems.len());
        out.push((size, grid, problems));
    }
    out
}

fn benches(c: &mut Criterion) {
    let problems = problems();
    let mut group = c.benchmark_group("lta_star_fixture");
    for (name, grid, problem) in &problems {
        group.bench_with_input(BenchmarkId::from_parameter(name), &(), |b, _| {
            b.iter(|| lta_star(black_box(grid), black_box(problem)).unwrap())
        });
    }
    group.finish();
    let mut group = c.benchmark_group("prepared_fixture");
    for (name, grid, problem) in &problems {
        let map = PreparedLta::new(grid.clone());
        group.bench_with_input(BenchmarkId::from_parameter(name), &(), |b, _| {
            b.iter(|| map.search(black_box(problem)).unwrap())
        });
    }
    group.finish();
    let mut group = c.benchmark_group("prepared_fixture_preparation");
    group.sample_size(10);
    for (name, grid, _) in &problems {
        group.bench_with_input(BenchmarkId::from_parameter(name), &(), |b, _| {
            b.iter(|| PreparedLta::new(black_box(grid).clone()))
        });
    }
    group.finish();
}

/// Moving AI street maps at 256, 512 and 1024 cells a side, margin 0: all of a map's
/// queries per iteration (time per query = median / the count printed).
fn scaling(c: &mut Criterion) {
    let maps = street_maps();
    let mut group = c.benchmark_group("lta_star_movingai_10_queries");
    group.sample_size(10);
    for (size, grid, problems) in &maps {
        group.bench_with_input(BenchmarkId::from_parameter(size), &(), |b, _| {
            b.iter(|| {
                problems
                    .iter()
                    .map(|p| lta_star(black_box(grid), p).unwrap().solution.length)
                    .sum::<f64>()
            })
        });
    }
    group.finish();
    let mut group = c.benchmark_group("prepared_movingai_queries");
    group.sample_size(10);
    for (size, grid, problems) in &maps {
        let map = PreparedLta::new(grid.clone());
        group.bench_with_input(BenchmarkId::from_parameter(size), &(), |b, _| {
            b.iter(|| {
                problems
                    .iter()
                    .map(|p| map.search(black_box(p)).unwrap().solution.length)
                    .sum::<f64>()
            })
        });
    }
    group.finish();
    let mut group = c.benchmark_group("prepared_movingai_preparation");
    group.sample_size(10);
    for (size, grid, _) in &maps {
        group.bench_with_input(BenchmarkId::from_parameter(size), &(), |b, _| {
            b.iter(|| PreparedLta::new(black_box(grid).clone()))
        });
    }
    group.finish();
}

criterion_group!(lta, benches, scaling);
criterion_main!(lta);

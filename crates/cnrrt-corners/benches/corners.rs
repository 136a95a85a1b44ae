//! Hot paths of cnrrt-corners on a hard 224×224 benchmark map: corner extraction and the
//! partition by a predicted mask.
use cnrrt_core::{Bounds, Point, Problem};
use cnrrt_corners::{convex_corners, convex_corners_into, partition_corners};
use cnrrt_grid::generate::{Density, GeneratorOptions, generate_map};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn benches(c: &mut Criterion) {
    // fixtures/maps/hard/map1.png (seed 301).
    let map = generate_map(Density::Hard, 301, &GeneratorOptions::default()).unwrap();
    let grid = map.planning.clone();
    c.bench_function("corners_224x224_hard", |b| {
        b.iter(|| convex_corners(black_box(&grid)))
    });
    let mut buf = Vec::new();
    c.bench_function("corners_224x224_hard_reused_buffer", |b| {
        b.iter(|| {
            convex_corners_into(black_box(&grid), &mut buf);
            buf.len()
        })
    });
    // A mask of discs of radius 6 around 12 points on the start-goal line: roughly what the
    // waypoint model predicts.
    let corners = convex_corners(&grid);
    let (s, g) = (map.start, map.goal);
    let centres: Vec<Point> = (1..=12).map(|k| s + (g - s) * (k as f64 / 13.0)).collect();
    let in_mask = |cell: cnrrt_corners::Cell| {
        let p = cell.point();
        centres.iter().any(|q| (p - q).norm_squared() <= 36.0)
    };
    let bounds = Bounds::new(Point::new(-0.5, -0.5), Point::new(223.5, 223.5)).unwrap();
    let problem = Problem::new(s, g, bounds).unwrap();
    c.bench_function("partition_hard_map", |b| {
        b.iter(|| partition_corners(black_box(&corners), in_mask, &problem))
    });
}

criterion_group!(corners, benches);
criterion_main!(corners);

//! Hot paths of cnrrt-grid: inflation, segment validity and reachability on a 224×224 map.
use cnrrt_core::{Point, Validity};
use cnrrt_grid::{OccupancyGrid, grid_steps};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

/// A 224×224 map with ~30 rectangles from a fixed linear congruential stream (no RNG crate,
/// so the benchmark input never changes).
fn cluttered_map() -> OccupancyGrid {
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = |n: usize| {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 33) as usize) % n
    };
    let mut grid = OccupancyGrid::new(224, 224).unwrap();
    for _ in 0..30 {
        let (r0, c0, h, w) = (next(210), next(210), 3 + next(25), 3 + next(25));
        for r in r0..(r0 + h).min(224) {
            for c in c0..(c0 + w).min(224) {
                *grid.get_mut(r, c).unwrap() = true;
            }
        }
    }
    grid
}

fn benches(c: &mut Criterion) {
    let raw = cluttered_map();
    c.bench_function("inflate_224x224_r3", |b| {
        b.iter(|| black_box(&raw).inflate(black_box(3.0)).unwrap())
    });
    c.bench_function("inflate_224x224_r2", |b| {
        b.iter(|| black_box(&raw).inflate(black_box(2.0)).unwrap())
    });

    let free = OccupancyGrid::new(224, 224).unwrap();
    // A 224-cell diagonal in general position (no lattice corners hit) ...
    let (a, z) = (Point::new(0.3, 0.1), Point::new(223.2, 222.9));
    assert!(free.is_valid_segment(&a, &z));
    c.bench_function("segment_diagonal_224_general", |b| {
        b.iter(|| black_box(&free).is_valid_segment(black_box(&a), black_box(&z)))
    });
    // ... and the exact corner-to-corner diagonal, which crosses 223 lattice corners and so
    // decides every boundary with the exact predicate.
    let (a, z) = (Point::new(0.0, 0.0), Point::new(223.0, 223.0));
    c.bench_function("segment_diagonal_224_lattice", |b| {
        b.iter(|| black_box(&free).is_valid_segment(black_box(&a), black_box(&z)))
    });
    // A shallow segment across the cluttered planning map (typical RRT* edge: 5 cells).
    let planning = raw.inflate(2.0).unwrap();
    let (a, z) = (Point::new(10.2, 100.7), Point::new(14.9, 102.3));
    c.bench_function("segment_5_cells", |b| {
        b.iter(|| black_box(&planning).is_valid_segment(black_box(&a), black_box(&z)))
    });
    // The practical profile's per-query walk, corner to corner across the cluttered map (its
    // budget and its unreachable-goal answer).
    let (from, to) = ((1, 1), (222, 222));
    assert!(grid_steps(&planning, from, to).is_some());
    c.bench_function("grid_steps_224_corner_to_corner", |b| {
        b.iter(|| grid_steps(black_box(&planning), black_box(from), black_box(to)))
    });
}

criterion_group!(grid, benches);
criterion_main!(grid);

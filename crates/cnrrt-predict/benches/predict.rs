//! Inference on one 224×224 map (the paper's query size), on one core, the walk channel a
//! four-channel model reads (and the octile walk channel a five-channel one reads), and the
//! model load; the walk channels and the squashed inference on the 1024² Berlin street map
//! too, where the walk's two searches cover a million cells, with the `detail` frame rule's
//! decision beside it (`predict_1024/detail`).
//! The model is `fixtures/models/guidance.onnx`, or the file named by `CNRRT_BENCH_MODEL`.
use cnrrt_core::Point;
use cnrrt_grid::OccupancyGrid;
use cnrrt_predict::{FramePolicy, Predictor};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::PathBuf;

fn model_path() -> PathBuf {
    std::env::var_os("CNRRT_BENCH_MODEL")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/models/guidance.onnx")
        })
}

fn map() -> OccupancyGrid {
    // A medium-looking map: a few blocks; the model's cost does not depend on the content.
    OccupancyGrid::from_fn(224, 224, |r, c| {
        (40..90).contains(&r) && (60..120).contains(&c)
            || (130..200).contains(&r) && (30..70).contains(&c)
            || (100..180).contains(&r) && (150..190).contains(&c)
    })
    .unwrap()
}

fn berlin_1024() -> OccupancyGrid {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/movingai/Berlin_0_1024.map");
    cnrrt_grid::io::load_map(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The free cell nearest to (`row`, `col`) along the diagonal (cell centres are at integer
/// coordinates, docs/conventions.md).
fn free_near(grid: &OccupancyGrid, row: usize, col: usize) -> Point {
    (0..grid.width().min(grid.height()))
        .flat_map(|k| {
            [
                (row + k, col + k),
                (row.saturating_sub(k), col.saturating_sub(k)),
            ]
        })
        .find(|&(r, c)| {
            r < grid.height() && c < grid.width() && !grid.cells()[r * grid.width() + c]
        })
        .map(|(r, c)| Point::new(c as f64, r as f64))
        .expect("the map has a free cell on its diagonal")
}

fn inference(c: &mut Criterion) {
    let path = model_path();
    let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let predictor = Predictor::from_bytes(&bytes, "guidance.onnx").unwrap();
    let grid = map();
    let (start, goal) = (Point::new(10.0, 10.0), Point::new(210.0, 210.0));
    c.bench_function("predict_224", |b| {
        b.iter(|| predictor.predict(black_box(&grid), &start, &goal).unwrap())
    });
    // The fourth input channel of a walk-encoded model: two breadth-first searches.
    c.bench_function("walk_channel_224", |b| {
        b.iter(|| cnrrt_dataset::walk_channel(black_box(&grid), &start, &goal))
    });
    // The fifth of an octile-walk model: two searches over 8-connected walks (docs/dataset.md).
    c.bench_function("octile_walk_channel_224", |b| {
        b.iter(|| cnrrt_dataset::octile_walk_channel(black_box(&grid), &start, &goal))
    });
    let berlin = berlin_1024();
    let (from, to) = (free_near(&berlin, 16, 16), free_near(&berlin, 1008, 1008));
    c.bench_function("walk_channel_1024", |b| {
        b.iter(|| cnrrt_dataset::walk_channel(black_box(&berlin), &from, &to))
    });
    c.bench_function("octile_walk_channel_1024", |b| {
        b.iter(|| cnrrt_dataset::octile_walk_channel(black_box(&berlin), &from, &to))
    });
    let mut large = c.benchmark_group("predict_1024");
    large.sample_size(20);
    large.bench_function("squash", |b| {
        b.iter(|| predictor.predict(black_box(&berlin), &from, &to).unwrap())
    });
    // The detail rule squashes this query too (a wide band of walks, thick blocks): the
    // difference from `squash` is what the rule's decision costs.
    let detail = predictor.clone().with_frame_policy(FramePolicy::DETAIL);
    assert_eq!(
        detail.frame_for(&berlin, &from, &to).scale(),
        1024.0 / 224.0
    );
    large.bench_function("detail", |b| {
        b.iter(|| detail.predict(black_box(&berlin), &from, &to).unwrap())
    });
    large.finish();
    c.bench_function("obstacle_thickness_1024", |b| {
        b.iter(|| cnrrt_predict::obstacle_thickness(black_box(&berlin)))
    });
    let mut group = c.benchmark_group("predictor_load");
    group.sample_size(10);
    group.bench_function("load_and_optimise", |b| {
        b.iter(|| Predictor::from_bytes(black_box(&bytes), "guidance.onnx").unwrap())
    });
    group.finish();
}

criterion_group!(benches, inference);
criterion_main!(benches);

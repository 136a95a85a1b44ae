//! Inference on one 224×224 map (the paper's query size), on one core, the walk channel a
//! four-channel model reads, and the model load.
//! The model is `fixtures/models/guidance.onnx`, or the file named by `CNRRT_BENCH_MODEL`.
use cnrrt_core::Point;
use cnrrt_grid::OccupancyGrid;
use cnrrt_predict::Predictor;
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
    let mut group = c.benchmark_group("predictor_load");
    group.sample_size(10);
    group.bench_function("load_and_optimise", |b| {
        b.iter(|| Predictor::from_bytes(black_box(&bytes), "guidance.onnx").unwrap())
    });
    group.finish();
}

criterion_group!(benches, inference);
criterion_main!(benches);

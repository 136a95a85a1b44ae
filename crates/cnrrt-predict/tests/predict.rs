//! The predictor against the shipped model: parity with Python, the size policy, and a typed
//! error for every malformed model.
use cnrrt_core::Point;
use cnrrt_grid::OccupancyGrid;
use cnrrt_grid::generate::{Density, GeneratorOptions, generate_map};
use cnrrt_predict::{FramePolicy, MaskKind, ModelFrame, PredictError, Prediction, Predictor};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn shipped() -> &'static Predictor {
    static P: OnceLock<Predictor> = OnceLock::new();
    P.get_or_init(|| Predictor::load(repo().join("fixtures/models/guidance.onnx")).unwrap())
}

/// A minimal `.npy` 1.0 reader (little-endian u1 / f4, C order) for the parity files.
fn read_npy(path: &Path) -> (String, Vec<usize>, Vec<u8>) {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(&bytes[..6], b"\x93NUMPY");
    let header_len = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
    let header = std::str::from_utf8(&bytes[10..10 + header_len]).unwrap();
    let descr = header.split("'descr': '").nth(1).unwrap();
    let descr = descr[..descr.find('\'').unwrap()].to_string();
    assert!(header.contains("'fortran_order': False"));
    let shape = header.split("'shape': (").nth(1).unwrap();
    let shape: Vec<usize> = shape[..shape.find(')').unwrap()]
        .split(',')
        .filter(|s| !s.trim().is_empty())
        .map(|s| s.trim().parse().unwrap())
        .collect();
    (descr, shape, bytes[10 + header_len..].to_vec())
}

/// `map`'s prediction equals the top-left of `padded`'s, cell for cell, in both regions.
fn assert_top_left_equal(map: &Prediction, padded: &Prediction) {
    let (w, h, pw) = (map.width(), map.height(), padded.width());
    for kind in [MaskKind::Waypoint, MaskKind::Path] {
        for r in 0..h {
            for c in 0..w {
                assert_eq!(
                    map.probabilities(kind)[r * w + c],
                    padded.probabilities(kind)[r * pw + c],
                    "{kind:?} at ({r}, {c})"
                );
            }
        }
    }
}

/// A parity input as the network reads it: channels 0-2 are stored as 0 or 1, the walk
/// channels (3 and the octile one, 4) as their bytes (training/parity.py).
fn decode_input(bytes: &[u8], cells: usize) -> Vec<f32> {
    bytes
        .iter()
        .enumerate()
        .map(|(i, &v)| {
            if i / cells >= 3 {
                f32::from(v) / 255.0
            } else {
                f32::from(v)
            }
        })
        .collect()
}

#[test]
fn rust_output_matches_python_within_1e_4() {
    let dir = repo().join("fixtures/models/parity");
    let (descr, shape, input) = read_npy(&dir.join("input.npy"));
    let channels = shipped().input_channels();
    assert_eq!(
        (descr.as_str(), shape.as_slice()),
        ("|u1", &[channels, 224, 224][..])
    );
    let (descr, shape, output) = read_npy(&dir.join("output.npy"));
    assert_eq!(
        (descr.as_str(), shape.as_slice()),
        ("<f4", &[2, 224, 224][..])
    );
    let expected: Vec<f32> = output
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    let x = decode_input(&input, 224 * 224);
    let got = shipped().run_encoded(&x).unwrap();
    assert_eq!(got.len(), expected.len());
    let worst = got
        .iter()
        .zip(&expected)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0f32, f32::max);
    assert!(worst <= 1e-4, "max |rust - python| = {worst}");
    // Not a trivial model: both regions are predicted somewhere and absent elsewhere.
    for ch in expected.chunks_exact(224 * 224) {
        assert!(ch.iter().any(|&p| p >= 0.5) && ch.iter().any(|&p| p < 0.5));
    }
}

#[test]
fn rust_matches_python_on_a_frame_of_another_size() {
    let dir = repo().join("fixtures/models/parity");
    let (_, shape, input) = read_npy(&dir.join("wide_input.npy"));
    assert_eq!(shape, [shipped().input_channels(), 256, 288]);
    let (_, shape, output) = read_npy(&dir.join("wide_output.npy"));
    assert_eq!(shape, [2, 256, 288]);
    let expected: Vec<f32> = output
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    let x = decode_input(&input, 256 * 288);
    assert!(shipped().runs_any_size());
    let got = shipped().run_frame(&x, 288, 256).unwrap();
    let worst = got
        .iter()
        .zip(&expected)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0f32, f32::max);
    assert_eq!(got.len(), expected.len());
    assert!(worst <= 1e-4, "max |rust - python| = {worst}");
}

/// Whether two predictions hold the same probabilities (their timings always differ).
fn same_probabilities(a: &Prediction, b: &Prediction) -> bool {
    [MaskKind::Waypoint, MaskKind::Path]
        .into_iter()
        .all(|kind| a.probabilities(kind) == b.probabilities(kind))
}

#[test]
fn a_native_frame_is_the_map_padded_to_the_frame_step() {
    // 300 x 260 under the native policy runs on a 320 x 288 frame: the same as predicting the
    // map padded with obstacles to that size, cell for cell; squashing differs.
    let wall = |r: usize, c: usize| (40..220).contains(&r) && (140..146).contains(&c);
    let map = OccupancyGrid::from_fn(300, 260, wall).unwrap();
    let padded =
        OccupancyGrid::from_fn(320, 288, |r, c| r >= 260 || c >= 300 || wall(r, c)).unwrap();
    let (s, g) = (Point::new(20.0, 130.0), Point::new(280.0, 130.0));
    let native = shipped()
        .clone()
        .with_frame_policy(FramePolicy::Native { max_side: 1024 });
    let a = native.predict(&map, &s, &g).unwrap();
    let b = native.predict(&padded, &s, &g).unwrap();
    assert_top_left_equal(&a, &b);
    let squashed = shipped().clone().with_frame_policy(FramePolicy::Squash);
    assert!(!same_probabilities(
        &squashed.predict(&map, &s, &g).unwrap(),
        &a
    ));
}

#[test]
fn the_size_rule_squashes_small_maps_and_runs_large_ones_natively() {
    // `auto:300`: a 300-cell map is squashed, a 320-cell one runs at native resolution;
    // each prediction equals the plain policy's, and the two plain policies differ.
    let rule = FramePolicy::BySize {
        squash_up_to: 300,
        max_side: 1024,
    };
    let (s, g) = (Point::new(20.0, 130.0), Point::new(280.0, 130.0));
    for (side, plain) in [
        (300, FramePolicy::Squash),
        (320, FramePolicy::Native { max_side: 1024 }),
    ] {
        let map = OccupancyGrid::from_fn(side, 260, |r, c| {
            (40..220).contains(&r) && (140..146).contains(&c)
        })
        .unwrap();
        let by_rule = shipped().clone().with_frame_policy(rule);
        let by_plain = shipped().clone().with_frame_policy(plain);
        let other = match plain {
            FramePolicy::Squash => FramePolicy::NATIVE,
            _ => FramePolicy::Squash,
        };
        let a = by_rule.predict(&map, &s, &g).unwrap();
        let plain_prediction = by_plain.predict(&map, &s, &g).unwrap();
        assert!(same_probabilities(&a, &plain_prediction), "{side}");
        let b = shipped().clone().with_frame_policy(other);
        let other_prediction = b.predict(&map, &s, &g).unwrap();
        assert!(!same_probabilities(&a, &other_prediction), "{side}");
    }
}

#[test]
fn the_detail_rule_predicts_as_the_plain_policy_it_chooses() {
    // A 448 map of one-cell walls 8 rows apart, open at alternate ends: the query down its
    // winding corridor is channelled, and its walls are thin (native by either test, so the
    // band test alone is checked too); across an open map every staircase ties and nothing
    // is thin (squash). Each prediction equals the plain policy's, reports its frame, and
    // differs from the other policy's.
    let maze = OccupancyGrid::from_fn(448, 448, |r, c| {
        r % 8 == 7 && if r % 16 == 7 { c < 440 } else { c > 7 }
    })
    .unwrap();
    let open = OccupancyGrid::new(448, 448).unwrap();
    let band_only = FramePolicy::Detail {
        max_side: 1024,
        band: cnrrt_predict::DETAIL_BAND,
        thin: 0,
    };
    let (top, bottom, corner) = (
        Point::new(2.0, 2.0),
        Point::new(2.0, 445.0),
        Point::new(445.0, 445.0),
    );
    let cases = [
        (&maze, bottom, FramePolicy::DETAIL, FramePolicy::NATIVE),
        (&maze, bottom, band_only, FramePolicy::NATIVE),
        (&open, corner, FramePolicy::DETAIL, FramePolicy::Squash),
    ];
    for (map, g, rule, plain) in cases {
        let by_rule = shipped().clone().with_frame_policy(rule);
        let a = by_rule.predict(map, &top, &g).unwrap();
        let chosen = by_rule.frame_for(map, &top, &g);
        assert_eq!(a.frame(), Some(&chosen));
        assert_eq!(
            chosen,
            ModelFrame::with_policy(448, 448, plain),
            "{rule} {plain}"
        );
        let plain_prediction = shipped()
            .clone()
            .with_frame_policy(plain)
            .predict(map, &top, &g);
        assert!(
            same_probabilities(&a, &plain_prediction.unwrap()),
            "{rule} {plain}"
        );
        let other = match plain {
            FramePolicy::Squash => FramePolicy::NATIVE,
            _ => FramePolicy::Squash,
        };
        let other_prediction = shipped()
            .clone()
            .with_frame_policy(other)
            .predict(map, &top, &g);
        assert!(
            !same_probabilities(&a, &other_prediction.unwrap()),
            "{rule} {plain}"
        );
    }
}

#[test]
fn the_python_input_is_the_rust_encoding_of_the_same_sample() {
    let dir = repo().join("fixtures/models/parity");
    let sample: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("sample.json")).unwrap()).unwrap();
    let density = match sample["density"].as_str().unwrap() {
        "sparse" => Density::Sparse,
        "medium" => Density::Medium,
        _ => Density::Hard,
    };
    let options = GeneratorOptions {
        margin: sample["margin"].as_f64().unwrap(),
        ..GeneratorOptions::default()
    };
    let map = generate_map(density, sample["seed"].as_u64().unwrap(), &options).unwrap();
    let xy = |k: &str| {
        Point::new(
            sample[k][0].as_f64().unwrap(),
            sample[k][1].as_f64().unwrap(),
        )
    };
    let encode = match shipped().input_channels() {
        cnrrt_predict::OCTILE_INPUT_CHANNELS => cnrrt_dataset::encode_input_with_octile_walk,
        cnrrt_predict::WALK_INPUT_CHANNELS => cnrrt_dataset::encode_input_with_walk,
        _ => cnrrt_dataset::encode_input,
    };
    let ours = encode(&map.planning, &xy("start"), &xy("goal"));
    let (_, _, python) = read_npy(&dir.join("input.npy"));
    assert_eq!(ours, decode_input(&python, 224 * 224));
}

#[test]
fn predictions_come_back_at_the_map_size() {
    let p = shipped();
    for (w, h) in [(224, 224), (100, 60), (300, 448), (1024, 1024)] {
        let grid = OccupancyGrid::from_fn(w, h, |r, c| (r / 16 + c / 16) % 5 == 0).unwrap();
        let start = Point::new(1.0, 1.0);
        let goal = Point::new((w - 2) as f64, (h - 2) as f64);
        let pred = p.predict(&grid, &start, &goal).unwrap();
        assert_eq!((pred.width(), pred.height()), (w, h));
        for kind in [MaskKind::Waypoint, MaskKind::Path] {
            let probs = pred.probabilities(kind);
            assert_eq!(probs.len(), w * h);
            assert!(probs.iter().all(|v| (0.0..=1.0).contains(v)));
            assert_eq!(pred.mask(kind, 0.5).width(), w);
        }
    }
}

#[test]
fn a_small_map_is_predicted_as_if_padded_with_obstacles() {
    // The policy says a small map is the top-left of an obstacle-filled frame: predicting the
    // small map must equal predicting that padded 224 x 224 map, cell for cell.
    let small = OccupancyGrid::from_fn(120, 90, |r, c| {
        (30..60).contains(&r) && (40..50).contains(&c)
    })
    .unwrap();
    let padded = OccupancyGrid::from_fn(224, 224, |r, c| {
        r >= 90 || c >= 120 || (30..60).contains(&r) && (40..50).contains(&c)
    })
    .unwrap();
    let (s, g) = (Point::new(5.0, 45.0), Point::new(110.0, 45.0));
    let a = shipped().predict(&small, &s, &g).unwrap();
    let b = shipped().predict(&padded, &s, &g).unwrap();
    assert_top_left_equal(&a, &b);
    assert_eq!(ModelFrame::new(120, 90).scale(), 1.0);
}

#[test]
fn the_predictor_is_shareable_and_deterministic_across_threads() {
    fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<Predictor>();
    let grid = OccupancyGrid::from_fn(224, 224, |r, c| {
        (60..160).contains(&r) && (100..120).contains(&c)
    })
    .unwrap();
    let (s, g) = (Point::new(20.0, 110.0), Point::new(200.0, 110.0));
    let reference = shipped().predict(&grid, &s, &g).unwrap();
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..3)
            .map(|_| scope.spawn(|| shipped().predict(&grid, &s, &g).unwrap()))
            .collect();
        for h in handles {
            let got = h.join().unwrap();
            assert_eq!(
                got.probabilities(MaskKind::Waypoint),
                reference.probabilities(MaskKind::Waypoint)
            );
            assert_eq!(
                got.probabilities(MaskKind::Path),
                reference.probabilities(MaskKind::Path)
            );
        }
    });
}

fn test_model(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/models")
        .join(name)
}

#[test]
fn a_model_with_symbolic_sizes_runs_at_224_and_at_other_frames() {
    let p = Predictor::load(test_model("symbolic_input.onnx")).unwrap();
    assert!(p.runs_any_size());
    // A 1x1 convolution with weights 0.1 over three channels of ones, then a sigmoid.
    let expected = 1.0 / (1.0 + (-0.3f32).exp());
    let out = p.run_encoded(&vec![1.0; 3 * 224 * 224]).unwrap();
    assert_eq!(out.len(), 2 * 224 * 224);
    assert!(out.iter().all(|v| (v - expected).abs() < 1e-6));
    let out = p.run_frame(&vec![1.0; 3 * 256 * 288], 288, 256).unwrap();
    assert_eq!(out.len(), 2 * 256 * 288);
    assert!(out.iter().all(|v| (v - expected).abs() < 1e-6));
    // A wrong input length is a typed error, not a panic.
    assert!(matches!(
        p.run_frame(&[1.0; 10], 288, 256),
        Err(PredictError::Inference { .. })
    ));
}

#[test]
fn a_model_fixed_at_224_squashes_larger_maps() {
    let p = Predictor::load(test_model("fixed_size.onnx"))
        .unwrap()
        .with_frame_policy(FramePolicy::Native { max_side: 1024 });
    assert!(!p.runs_any_size());
    assert_eq!(p.frame_policy(), FramePolicy::Squash);
    let grid = OccupancyGrid::new(500, 300).unwrap();
    let pred = p
        .predict(&grid, &Point::new(1.0, 1.0), &Point::new(400.0, 200.0))
        .unwrap();
    assert_eq!((pred.width(), pred.height()), (500, 300));
}

#[test]
fn every_malformed_model_is_a_typed_error_naming_the_file() {
    let dir = std::env::temp_dir().join(format!("cnrrt-predict-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let empty = dir.join("empty.onnx");
    std::fs::write(&empty, b"").unwrap();
    let text = dir.join("text.onnx");
    std::fs::write(&text, b"this is not a protobuf at all\n").unwrap();
    let truncated = dir.join("truncated.onnx");
    let shipped_bytes = std::fs::read(repo().join("fixtures/models/guidance.onnx")).unwrap();
    std::fs::write(&truncated, &shipped_bytes[..shipped_bytes.len() / 2]).unwrap();

    let err = |p: &Path| Predictor::load(p).unwrap_err();
    let missing = dir.join("missing.onnx");
    assert!(matches!(err(&missing), PredictError::Io { .. }));
    assert!(matches!(err(&dir), PredictError::Io { .. }));
    for bad in [&empty, &text, &truncated] {
        let e = err(bad);
        assert!(
            matches!(e, PredictError::NotOnnx { .. }),
            "{}: {e}",
            bad.display()
        );
    }
    type Check = fn(&PredictError) -> bool;
    let cases: [(&str, Check); 4] = [
        ("one_input_channel.onnx", |e| {
            matches!(e, PredictError::InputChannels { found: 1, .. })
        }),
        ("wrong_input_size.onnx", |e| {
            matches!(e, PredictError::InputShape { .. })
        }),
        ("three_output_channels.onnx", |e| {
            matches!(e, PredictError::OutputChannels { found: 3, .. })
        }),
        ("half_size_output.onnx", |e| {
            matches!(e, PredictError::OutputShape { .. })
        }),
    ];
    for (name, is_expected) in cases {
        let path = test_model(name);
        let e = err(&path);
        assert!(is_expected(&e), "{name}: {e:?}");
        let message = e.to_string();
        assert!(message.contains(name), "{message}");
        assert!(message.contains("expected"), "{message}");
        assert!(!message.contains('\n'), "{message}");
    }
    for e in [err(&missing), err(&text)] {
        let message = e.to_string();
        assert!(
            message.contains("expected") && !message.contains('\n'),
            "{message}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn non_finite_points_are_rejected() {
    let grid = OccupancyGrid::new(50, 50).unwrap();
    let e = shipped()
        .predict(&grid, &Point::new(f64::NAN, 1.0), &Point::new(3.0, 3.0))
        .unwrap_err();
    assert!(matches!(e, PredictError::Query(_)));
}

/// A four-channel model is fed the walk encoding: on a 224 map exactly
/// `encode_input_with_walk`, and on a larger one the walk of the full-resolution grid pooled
/// into the frame, so a one-cell gap that squashing closes still carries the walk.
#[test]
fn a_four_channel_model_reads_the_walk_of_the_planning_grid() {
    let p = Predictor::load(test_model("walk_selector.onnx")).unwrap();
    assert_eq!(p.input_channels(), cnrrt_predict::WALK_INPUT_CHANNELS);
    // A wall across the map at column 110 with a one-cell gap at row 100.
    let wall = |side: usize| move |r: usize, c: usize| c == side / 2 - 2 && r != 100;
    let grid = OccupancyGrid::from_fn(224, 224, wall(224)).unwrap();
    let (s, g) = (Point::new(20.0, 20.0), Point::new(200.0, 200.0));
    let walk = cnrrt_dataset::walk_channel(&grid, &s, &g);
    let got = p.predict(&grid, &s, &g).unwrap();
    let expected: Vec<f32> = walk.iter().map(|&q| f32::from(q) / 255.0).collect();
    assert_eq!(got.probabilities(MaskKind::Waypoint), &expected[..]);
    let x = cnrrt_dataset::encode_input_with_walk(&grid, &s, &g);
    assert_eq!(&x[3 * 224 * 224..], &expected[..]);
    assert_eq!(got.probabilities(MaskKind::Path), &x[..224 * 224]);

    // 448 a side, squashed 2:1: the gap closes in the frame's grid, not in the walk.
    let big = OccupancyGrid::from_fn(448, 448, wall(448)).unwrap();
    let (s, g) = (Point::new(40.0, 40.0), Point::new(400.0, 400.0));
    let frame = ModelFrame::new(448, 448);
    let framed = frame.grid(&big);
    assert!(!cnrrt_grid::Regions::new(&framed).connected((20, 20), (200, 200)));
    let walk = cnrrt_dataset::walk_channel(&big, &s, &g);
    let pooled: Vec<f32> = frame.to_map(
        &frame
            .to_frame_max(&walk)
            .iter()
            .map(|&q| f32::from(q) / 255.0)
            .collect::<Vec<_>>(),
    );
    let got = p.predict(&big, &s, &g).unwrap();
    assert_eq!(got.probabilities(MaskKind::Waypoint), &pooled[..]);
    assert!(got.probabilities(MaskKind::Waypoint)[400 * 448 + 400] > 0.9);
}

/// A five-channel model is fed the octile walk encoding: on a 224 map exactly
/// `encode_input_with_octile_walk`, and on a larger one each walk of the full-resolution
/// grid pooled into the frame.
#[test]
fn a_five_channel_model_reads_both_walks_of_the_planning_grid() {
    let p = Predictor::load(test_model("octile_selector.onnx")).unwrap();
    assert_eq!(p.input_channels(), cnrrt_predict::OCTILE_INPUT_CHANNELS);
    let to_f32 = |q: &[u8]| {
        q.iter()
            .map(|&b| f32::from(b) / 255.0)
            .collect::<Vec<f32>>()
    };
    // Open ground with a block in the middle: the octile walk's band is narrower than the
    // 4-connected one, so the two channels differ.
    let block = |side: usize| {
        move |r: usize, c: usize| {
            (side / 3..side / 2).contains(&r) && (side / 3..side / 2).contains(&c)
        }
    };
    let grid = OccupancyGrid::from_fn(224, 224, block(224)).unwrap();
    let (s, g) = (Point::new(20.0, 30.0), Point::new(200.0, 190.0));
    let got = p.predict(&grid, &s, &g).unwrap();
    let octile = to_f32(&cnrrt_dataset::octile_walk_channel(&grid, &s, &g));
    let four = to_f32(&cnrrt_dataset::walk_channel(&grid, &s, &g));
    assert_ne!(octile, four);
    assert_eq!(got.probabilities(MaskKind::Waypoint), &octile[..]);
    assert_eq!(got.probabilities(MaskKind::Path), &four[..]);
    let x = cnrrt_dataset::encode_input_with_octile_walk(&grid, &s, &g);
    assert_eq!(&x[4 * 224 * 224..], &octile[..]);

    // 448 a side, squashed 2:1: each channel is its full-resolution walk, max-pooled.
    let big = OccupancyGrid::from_fn(448, 448, block(448)).unwrap();
    let (s, g) = (Point::new(40.0, 60.0), Point::new(400.0, 380.0));
    let frame = ModelFrame::new(448, 448);
    let pooled = |q: Vec<u8>| frame.to_map(&to_f32(&frame.to_frame_max(&q)));
    let got = p.predict(&big, &s, &g).unwrap();
    assert_eq!(
        got.probabilities(MaskKind::Waypoint),
        &pooled(cnrrt_dataset::octile_walk_channel(&big, &s, &g))[..]
    );
    assert_eq!(
        got.probabilities(MaskKind::Path),
        &pooled(cnrrt_dataset::walk_channel(&big, &s, &g))[..]
    );
}

/// The octile gate clears the waypoint region where the octile walk byte is below the gate,
/// leaves it elsewhere and leaves the path region alone (here the model's waypoint output is
/// the octile walk itself and its path output the 4-connected walk).
#[test]
fn the_octile_gate_clears_the_waypoint_region_off_the_cheap_walks() {
    let p = Predictor::load(test_model("octile_selector.onnx")).unwrap();
    assert_eq!(p.octile_gate(), 0);
    let grid = OccupancyGrid::from_fn(224, 224, |r, c| (80..120).contains(&r) && c > 40).unwrap();
    let (s, g) = (Point::new(20.0, 30.0), Point::new(200.0, 190.0));
    let plain = p.predict(&grid, &s, &g).unwrap();
    let octile = cnrrt_dataset::octile_walk_channel(&grid, &s, &g);
    for gate in [1u8, 128, 255] {
        let gated = p
            .clone()
            .with_octile_gate(gate)
            .predict(&grid, &s, &g)
            .unwrap();
        assert_eq!(
            gated.probabilities(MaskKind::Path),
            plain.probabilities(MaskKind::Path)
        );
        let (mut cleared, mut kept) = (0, 0);
        for ((&got, &was), &q) in (gated.probabilities(MaskKind::Waypoint).iter())
            .zip(plain.probabilities(MaskKind::Waypoint))
            .zip(&octile)
        {
            if q < gate {
                assert_eq!(got, 0.0);
                cleared += usize::from(was > 0.0);
            } else {
                assert_eq!(got, was);
                kept += 1;
            }
        }
        assert!(
            kept > 0 && (gate == 1 || cleared > 0),
            "gate {gate}: {kept} kept, {cleared} cleared"
        );
    }
}

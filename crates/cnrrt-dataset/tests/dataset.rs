//! The encoding, the labels and the on-disk format, checked against their definitions.
use cnrrt_core::Point;
use cnrrt_corners::convex_corners;
use cnrrt_dataset::{
    DatasetOptions, Split, WALK_SCALE, build, encode_input, encode_input_with_octile_walk,
    encode_input_with_walk, npy, octile_walk_channel, path_mask, walk_channel, waypoint_mask,
    write,
};
use cnrrt_grid::{
    OCTILE_STRAIGHT, OccupancyGrid, UNREACHED, grid_octile_field, grid_steps, segment_cells,
};
use proptest::prelude::*;

fn small() -> DatasetOptions {
    DatasetOptions {
        maps: 10,
        pairs_per_map: 3,
        ..DatasetOptions::default()
    }
}

fn unpack(row_bytes: &[u8], width: usize) -> Vec<u8> {
    let per_row = width.div_ceil(8);
    row_bytes
        .chunks(per_row)
        .flat_map(|r| (0..width).map(move |i| (r[i / 8] >> (7 - i % 8)) & 1))
        .collect()
}

#[test]
fn encoding_follows_its_definition() {
    let g = OccupancyGrid::from_fn(30, 20, |r, c| (r * 7 + c * 3) % 5 == 0).unwrap();
    let (s, t) = (Point::new(4.0, 5.0), Point::new(25.0, 17.0));
    let x = encode_input(&g, &s, &t);
    let n = 600;
    assert_eq!(x.len(), 3 * n);
    for r in 0..20 {
        for c in 0..30 {
            let i = r * 30 + c;
            let occ = g.get(r, c).unwrap();
            assert_eq!(x[i], if occ { 0.0 } else { 1.0 });
            assert_eq!(x[n + i], if occ { 1.0 } else { 0.0 });
            let p = Point::new(c as f64, r as f64);
            let near = (p - s).norm() <= 3.0 || (p - t).norm() <= 3.0;
            assert_eq!(x[2 * n + i], if near { 1.0 } else { 0.0 }, "({r}, {c})");
        }
    }
}

#[test]
fn masks_follow_their_definitions() {
    let g = OccupancyGrid::new(40, 30).unwrap();
    let wps = [Point::new(10.0, 10.0), Point::new(38.0, 2.0)];
    let m = waypoint_mask(&g, &wps);
    for r in 0..30 {
        for c in 0..40 {
            let p = Point::new(c as f64, r as f64);
            let inside = wps.iter().any(|w| (p - w).norm() <= 6.0);
            assert_eq!(m[r * 40 + c], u8::from(inside));
        }
    }
    let path = [
        Point::new(1.0, 1.0),
        Point::new(20.0, 25.0),
        Point::new(35.0, 25.0),
    ];
    let pm = path_mask(&g, &path);
    let touched: Vec<(i64, i64)> = path
        .windows(2)
        .flat_map(|s| segment_cells(&s[0], &s[1]))
        .collect();
    for r in 0..30i64 {
        for c in 0..40i64 {
            let near = touched
                .iter()
                .any(|&(tr, tc)| (((tr - r).pow(2) + (tc - c).pow(2)) as f64) <= 9.0);
            assert_eq!(pm[(r * 40 + c) as usize], u8::from(near), "({r}, {c})");
        }
    }
}

#[test]
fn built_dataset_is_deterministic_whatever_the_threads() {
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let two = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let a = one.install(|| build(&small(), |_| {})).unwrap();
    let b = two.install(|| build(&small(), |_| {})).unwrap();
    assert_eq!(a.maps, b.maps);
    assert_eq!(a.samples, b.samples);
}

#[test]
fn labels_come_from_the_exact_path_and_splits_are_by_map() {
    let data = build(&small(), |_| {}).unwrap();
    assert_eq!(data.maps.len(), 10);
    assert_eq!(data.samples.len(), 30);
    let w = data.options.generator.width;
    for s in &data.samples {
        let g = &data.maps[s.map].planning;
        let corners = convex_corners(g);
        for wp in &s.waypoints {
            assert!(corners.iter().any(|c| c.point() == *wp));
        }
        let mask = unpack(&s.waypoint_mask, w);
        for wp in &s.waypoints {
            assert_eq!(mask[wp.y as usize * w + wp.x as usize], 1);
        }
        let pm = unpack(&s.path_mask, w);
        for p in [s.start, s.goal] {
            assert_eq!(pm[p.y as usize * w + p.x as usize], 1);
        }
        assert!(s.length >= (s.goal - s.start).norm());
    }
    let splits: Vec<Split> = data.maps.iter().map(|m| m.split).collect();
    assert_eq!(splits.iter().filter(|&&s| s == Split::Train).count(), 8);
    assert_eq!(splits[8], Split::Val);
    assert_eq!(splits[9], Split::Test);
    assert!(
        data.maps.iter().all(|m| m.seed >= 10_000),
        "benchmark seeds must not be trained on"
    );
}

#[test]
fn files_are_valid_npy_with_the_documented_shapes() {
    let data = build(
        &DatasetOptions {
            maps: 3,
            pairs_per_map: 2,
            ..DatasetOptions::default()
        },
        |_| {},
    )
    .unwrap();
    let dir = std::env::temp_dir().join(format!("cnrrt-dataset-{}", std::process::id()));
    write(&data, &dir).unwrap();
    for (file, shape, descr) in [
        ("maps.npy", "(3, 224, 224)", "|u1"),
        ("samples.npy", "(6, 5)", "<i4"),
        ("waypoints.npy", "(6, 224, 28)", "|u1"),
        ("paths.npy", "(6, 224, 28)", "|u1"),
        ("encoding_check.npy", "(2, 3, 224, 224)", "<f4"),
        ("walks.npy", "(6, 224, 224)", "|u1"),
        ("octile_walks.npy", "(6, 224, 224)", "|u1"),
    ] {
        let bytes = std::fs::read(dir.join(file)).unwrap();
        assert_eq!(&bytes[..8], b"\x93NUMPY\x01\x00", "{file}");
        let len = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
        assert_eq!((10 + len) % 64, 0, "{file}: header not aligned");
        let header = std::str::from_utf8(&bytes[10..10 + len]).unwrap();
        assert!(
            header.contains(&format!("'shape': {shape}")),
            "{file}: {header}"
        );
        assert!(header.contains(descr), "{file}: {header}");
        let count: usize = shape
            .trim_matches(|c| c == '(' || c == ')')
            .split(", ")
            .map(|d| d.parse::<usize>().unwrap())
            .product();
        let size = if descr == "|u1" { 1 } else { 4 };
        assert_eq!(bytes.len(), 10 + len + count * size, "{file}");
    }
    // walks.npy holds each sample's walk channel, in sample order.
    let bytes = std::fs::read(dir.join("walks.npy")).unwrap();
    let len = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
    let n = 224 * 224;
    for (i, s) in data.samples.iter().enumerate() {
        let q = walk_channel(&data.maps[s.map].planning, &s.start, &s.goal);
        assert_eq!(
            &bytes[10 + len + i * n..10 + len + (i + 1) * n],
            &q[..],
            "sample {i}"
        );
        assert!(
            q.contains(&255),
            "sample {i}: LTA* joined it, so a walk exists"
        );
    }
    // And octile_walks.npy each sample's octile walk channel.
    let bytes = std::fs::read(dir.join("octile_walks.npy")).unwrap();
    let len = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
    for (i, s) in data.samples.iter().enumerate() {
        let q = octile_walk_channel(&data.maps[s.map].planning, &s.start, &s.goal);
        assert_eq!(
            &bytes[10 + len + i * n..10 + len + (i + 1) * n],
            &q[..],
            "sample {i}"
        );
        assert!(q.contains(&255), "sample {i}");
    }
    let index: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("index.json")).unwrap()).unwrap();
    assert_eq!(index["samples"], 6);
    assert_eq!(index["splits"]["train"], serde_json::json!([0, 1, 2]));
    assert!(npy::write(&mut Vec::new(), &[2, 2], &[1u8, 2, 3]).is_err());
}

/// With families, the map kinds cycle densities then families, each map is the family
/// generator's map for its seed, city crops take the cities in turn and index.json names the
/// city of each, every label comes from a valid LTA* path, and city crops without a source are
/// a typed error.
#[test]
fn families_mix_in_and_regenerate_from_their_seeds() {
    use cnrrt_dataset::{DatasetError, MapKind};
    use cnrrt_grid::families::{Family, city_crop, generate_family_map, rotated_city_crop};
    let cities = vec![
        OccupancyGrid::from_fn(300, 260, |r, c| r % 37 < 6 && c % 41 > 12).unwrap(),
        OccupancyGrid::from_fn(240, 240, |r, c| r % 19 < 3 && c % 23 > 5).unwrap(),
    ];
    let names = ["wide.map".to_string(), "narrow.map".to_string()];
    let options = DatasetOptions {
        maps: 16,
        pairs_per_map: 2,
        families: vec![Family::Maze, Family::CityCrop],
        cities: cities.clone(),
        city_names: names.to_vec(),
        ..DatasetOptions::default()
    };
    let data = build(&options, |_| {}).unwrap();
    let dir = std::env::temp_dir().join(format!("cnrrt-dataset-cities-{}", std::process::id()));
    write(&data, &dir).unwrap();
    let index: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("index.json")).unwrap()).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(index["cities"], serde_json::json!(names));
    let g = &options.generator;
    let mut crops = 0;
    for (i, m) in data.maps.iter().enumerate() {
        let seed = options.first_seed + i as u64;
        assert_eq!(m.seed, seed);
        let entry = &index["map_list"][i];
        match (i % 5, m.kind) {
            (3, MapKind::Family(Family::Maze)) => {
                assert_eq!(
                    m.planning,
                    generate_family_map(Family::Maze, seed, g).unwrap().planning
                );
                assert!(entry.get("city").is_none());
            }
            (4, MapKind::Family(Family::CityCrop)) => {
                // The k-th crop is cut from city k mod 2, and the index says which.
                let k = crops % cities.len();
                assert_eq!(m.planning, city_crop(&cities[k], seed, g).unwrap().planning);
                assert_eq!(entry["city"], names[k].as_str());
                crops += 1;
            }
            (k, MapKind::Polygons(_)) if k < 3 => assert!(entry.get("city").is_none()),
            (k, kind) => panic!("map {i} (slot {k}) is {kind:?}"),
        }
    }
    assert_eq!(crops, 3);
    for s in &data.samples {
        let planning = &data.maps[s.map].planning;
        let mut path = vec![s.start];
        path.extend(&s.waypoints);
        path.push(s.goal);
        assert!(cnrrt_grid::reference::is_valid_path_brute_force(
            planning, &path
        ));
        assert!((cnrrt_core::path_length(&path) - s.length).abs() < 1e-6);
    }
    // Turned crops replace the city crops only, each the rotated crop of its seed and city,
    // and index.json says the crops were turned.
    let rotated = DatasetOptions {
        rotate_city_crops: true,
        ..options.clone()
    };
    let turned = build(&rotated, |_| {}).unwrap();
    let mut crops = 0;
    for (i, (a, b)) in data.maps.iter().zip(&turned.maps).enumerate() {
        if b.kind == MapKind::Family(Family::CityCrop) {
            let k = crops % cities.len();
            let want = rotated_city_crop(&cities[k], b.seed, g).unwrap().planning;
            assert_eq!(b.planning, want, "map {i}");
            assert_ne!(a.planning, b.planning, "map {i}");
            crops += 1;
        } else {
            assert_eq!(a.planning, b.planning, "map {i}");
        }
    }
    assert_eq!(crops, 3);
    let dir = std::env::temp_dir().join(format!("cnrrt-dataset-turned-{}", std::process::id()));
    write(&turned, &dir).unwrap();
    let index: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("index.json")).unwrap()).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(index["rotate_city_crops"], true);
    let no_crops = DatasetOptions {
        families: vec![Family::Maze],
        ..rotated
    };
    assert!(matches!(
        build(&no_crops, |_| {}),
        Err(DatasetError::RotateWithoutCityCrops)
    ));
    let no_city = DatasetOptions {
        cities: Vec::new(),
        ..options
    };
    assert!(matches!(build(&no_city, |_| {}), Err(DatasetError::NoCity)));
}

/// The walk channel's byte from its definition, with the detour measured by `grid_steps` (an
/// A* search of its own) between the cells: the fewest steps start → cell → goal against the
/// fewest start → goal.
fn walk_by_definition(g: &OccupancyGrid, s: (usize, usize), t: (usize, usize)) -> Vec<u8> {
    let Some(best) = grid_steps(g, s, t) else {
        return vec![0; g.width() * g.height()];
    };
    (0..g.height())
        .flat_map(|r| (0..g.width()).map(move |c| (r, c)))
        .map(
            |cell| match (grid_steps(g, s, cell), grid_steps(g, cell, t)) {
                (Some(a), Some(b)) => {
                    let d = (WALK_SCALE as f64) + (a + b - best) as f64;
                    (255.0 * WALK_SCALE as f64 / d).round() as u8
                }
                _ => 0,
            },
        )
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]
    /// Against its definition, the same from either end, and 255 exactly on shortest walks.
    #[test]
    fn walk_channel_follows_its_definition(
        (w, h) in (1usize..14, 1usize..14),
        bits in proptest::collection::vec(proptest::bool::weighted(0.3), 14 * 14),
        ends in ((0usize..14, 0usize..14), (0usize..14, 0usize..14)),
    ) {
        let g = OccupancyGrid::from_cells(w, h, bits[..w * h].to_vec()).unwrap();
        let (s, t) = ((ends.0.0 % h, ends.0.1 % w), (ends.1.0 % h, ends.1.1 % w));
        let point = |(r, c): (usize, usize)| Point::new(c as f64, r as f64);
        let q = walk_channel(&g, &point(s), &point(t));
        // On free endpoints the definition holds as written (an occupied start reaches
        // nothing by grid_steps, and its field starts from it anyway, so compare only there).
        if g.get(s.0, s.1) == Some(false) && g.get(t.0, t.1) == Some(false) {
            prop_assert_eq!(&q, &walk_by_definition(&g, s, t));
            if grid_steps(&g, s, t).is_some() {
                prop_assert_eq!(q[s.0 * w + s.1], 255);
                prop_assert_eq!(q[t.0 * w + t.1], 255);
            }
        }
        prop_assert_eq!(&q, &walk_channel(&g, &point(t), &point(s)));
        for (i, &occ) in g.cells().iter().enumerate() {
            if occ {
                prop_assert_eq!(q[i], 0);
            }
        }
    }
}

/// The octile walk channel's byte from its definition, in floating point: the octile costs
/// start → cell and cell → goal ([`grid_octile_field`], checked against a relaxation by the
/// segment rule in cnrrt-grid) against the least such sum, in straight steps.
fn octile_walk_by_definition(g: &OccupancyGrid, s: (usize, usize), t: (usize, usize)) -> Vec<u8> {
    let (a, b) = (grid_octile_field(g, s), grid_octile_field(g, t));
    let through: Vec<Option<f64>> = (0..a.len())
        .map(|i| {
            (a[i] != UNREACHED && b[i] != UNREACHED && !g.cells()[i])
                .then(|| f64::from(a[i]) + f64::from(b[i]))
        })
        .collect();
    let Some(best) = through.iter().flatten().copied().reduce(f64::min) else {
        return vec![0; a.len()];
    };
    through
        .iter()
        .map(|t| match t {
            Some(t) => {
                let e = (t - best) / f64::from(OCTILE_STRAIGHT);
                (255.0 * f64::from(WALK_SCALE) / (f64::from(WALK_SCALE) + e)).round() as u8
            }
            None => 0,
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]
    /// Against its definition (the byte formula over `grid_octile_field`, which cnrrt-grid
    /// checks against a relaxation by the segment rule), the same from either end, 255 on the
    /// endpoints of a joined query, 0 exactly where the 4-connected channel is 0 (the same
    /// cells are reached), and in the five-channel encoding after the four.
    #[test]
    fn octile_walk_channel_follows_its_definition(
        (w, h) in (1usize..14, 1usize..14),
        bits in proptest::collection::vec(proptest::bool::weighted(0.3), 14 * 14),
        ends in ((0usize..14, 0usize..14), (0usize..14, 0usize..14)),
    ) {
        let g = OccupancyGrid::from_cells(w, h, bits[..w * h].to_vec()).unwrap();
        let (s, t) = ((ends.0.0 % h, ends.0.1 % w), (ends.1.0 % h, ends.1.1 % w));
        let point = |(r, c): (usize, usize)| Point::new(c as f64, r as f64);
        let q = octile_walk_channel(&g, &point(s), &point(t));
        prop_assert_eq!(&q, &octile_walk_by_definition(&g, s, t));
        prop_assert_eq!(&q, &octile_walk_channel(&g, &point(t), &point(s)));
        let four = walk_channel(&g, &point(s), &point(t));
        for i in 0..w * h {
            prop_assert_eq!(q[i] == 0, four[i] == 0, "cell {}", i);
        }
        if g.get(s.0, s.1) == Some(false) && grid_steps(&g, s, t).is_some() {
            prop_assert_eq!(q[s.0 * w + s.1], 255);
            prop_assert_eq!(q[t.0 * w + t.1], 255);
        }
        let x = encode_input_with_octile_walk(&g, &point(s), &point(t));
        prop_assert_eq!(&x[..4 * w * h], &encode_input_with_walk(&g, &point(s), &point(t))[..]);
        let fifth: Vec<f32> = q.iter().map(|&b| f32::from(b) / 255.0).collect();
        prop_assert_eq!(&x[4 * w * h..], &fifth[..]);
    }
}

#[test]
fn walk_channel_is_zero_without_a_walk_and_off_the_map() {
    // A wall across the map: start and goal are not joined.
    let g = OccupancyGrid::from_ascii("....\n####\n....").unwrap();
    let zero = vec![0u8; 12];
    assert_eq!(
        walk_channel(&g, &Point::new(0.0, 0.0), &Point::new(0.0, 2.0)),
        zero
    );
    assert_eq!(
        walk_channel(&g, &Point::new(0.0, 0.0), &Point::new(9.0, 0.0)),
        zero
    );
    let x = encode_input_with_walk(&g, &Point::new(0.0, 0.0), &Point::new(3.0, 0.0));
    assert_eq!(x.len(), 4 * 12);
    assert_eq!(
        &x[..36],
        &encode_input(&g, &Point::new(0.0, 0.0), &Point::new(3.0, 0.0))[..]
    );
    assert_eq!(&x[36..40], &[1.0; 4]); // the top row is the shortest walk
    assert_eq!(&x[40..], &[0.0; 8]);
}

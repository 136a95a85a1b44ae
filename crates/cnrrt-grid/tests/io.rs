//! Map formats: round trips, the real Moving AI files, typed errors, and no panic on any bytes.
use cnrrt_grid::io::{self, ScenarioEntry};
use cnrrt_grid::{MapErrorKind, OccupancyGrid};
use proptest::prelude::*;
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cnrrt-grid-io-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// The committed Moving AI maps (fixtures/movingai).
fn movingai_dir(name: &str) -> Option<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    [root.join("fixtures/movingai")]
        .into_iter()
        .map(|d| d.join(name))
        .find(|p| p.exists())
        .and_then(|p| p.parent().map(Path::to_path_buf))
}

fn sample_grid() -> OccupancyGrid {
    OccupancyGrid::from_fn(37, 23, |r, c| (r * 31 + c * 17) % 7 == 0 || r == 0).unwrap()
}

#[test]
fn every_format_round_trips() {
    let g = sample_grid();
    for name in ["a.png", "a.pgm", "a.map", "a.yaml"] {
        let path = tmp(name);
        io::save_map(&g, &path).unwrap();
        assert_eq!(io::load_map(&path).unwrap(), g, "{name}");
    }
    // 1×1 and 1×N maps too
    for g in [
        OccupancyGrid::new(1, 1).unwrap(),
        OccupancyGrid::from_fn(9, 1, |_, c| c % 2 == 0).unwrap(),
    ] {
        for name in ["b.png", "b.map"] {
            let path = tmp(name);
            io::save_map(&g, &path).unwrap();
            assert_eq!(io::load_map(&path).unwrap(), g);
        }
    }
}

#[test]
fn ros_map_keeps_resolution_and_origin_and_reads_thresholds() {
    let mut map = io::RosMap::new(sample_grid());
    map.resolution = 0.05;
    map.origin = [-10.0, 2.5, 0.0];
    let path = tmp("ros.yaml");
    io::save_ros_map(&map, &path).unwrap();
    assert_eq!(io::load_ros_map(&path).unwrap(), map);

    // A hand-written map_server file with negate and an unknown (mid-grey) pixel.
    let pgm = b"P5\n3 1\n255\n\x00\xcd\xfe";
    std::fs::write(tmp("hand.pgm"), pgm).unwrap();
    let yaml = "image: hand.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n";
    std::fs::write(tmp("hand.yaml"), yaml).unwrap();
    // 0 → occupancy 1.0 (occupied); 205 → 0.196.. (unknown → occupied); 254 → 0.004 (free)
    assert_eq!(
        io::load_map(tmp("hand.yaml")).unwrap().cells(),
        &[true, true, false]
    );
    std::fs::write(tmp("neg.yaml"), yaml.replace("negate: 0", "negate: 1")).unwrap();
    assert_eq!(
        io::load_map(tmp("neg.yaml")).unwrap().cells(),
        &[false, true, true]
    );
}

#[test]
fn real_moving_ai_maps_load_with_the_right_size_and_free_cells() {
    for (name, size) in [
        ("Berlin_0_256.map", 256),
        ("Boston_0_256.map", 256),
        ("Paris_0_256.map", 256),
        ("Berlin_0_512.map", 512),
        ("Berlin_0_1024.map", 1024),
    ] {
        let Some(dir) = movingai_dir(name) else {
            assert!(size > 256, "{name} is committed under fixtures/movingai");
            eprintln!("{name}: not on this machine, skipped");
            continue;
        };
        let path = dir.join(name);
        let text = std::fs::read_to_string(&path).unwrap();
        let g = io::load_map(&path).unwrap();
        assert_eq!((g.width(), g.height()), (size, size), "{name}");
        // count free cells independently from the text
        let free = text
            .lines()
            .skip(4)
            .flat_map(|l| l.chars())
            .filter(|&c| c == '.' || c == 'G')
            .count();
        assert_eq!(g.cells().iter().filter(|&&o| !o).count(), free, "{name}");
        // every scenario endpoint lies on a free cell
        let scen = io::load_scen(dir.join(format!("{name}.scen"))).unwrap();
        assert!(scen.len() > 100);
        for e in &scen {
            assert_eq!((e.width, e.height), (size, size));
            assert_eq!(
                g.get(e.start.1, e.start.0),
                Some(false),
                "{name} start {:?}",
                e.start
            );
            assert_eq!(
                g.get(e.goal.1, e.goal.0),
                Some(false),
                "{name} goal {:?}",
                e.goal
            );
        }
    }
}

#[test]
fn scen_round_trips() {
    let entries = vec![
        ScenarioEntry {
            bucket: 0,
            map: "m.map".into(),
            width: 8,
            height: 8,
            start: (1, 2),
            goal: (3, 4),
            optimal: 2.82842712,
        },
        ScenarioEntry {
            bucket: 7,
            map: "m.map".into(),
            width: 8,
            height: 8,
            start: (0, 0),
            goal: (7, 7),
            optimal: 9.89949494,
        },
    ];
    let path = tmp("x.scen");
    io::save_scen(&entries, &path).unwrap();
    assert_eq!(io::load_scen(&path).unwrap(), entries);
}

fn kind_of(path: &Path) -> MapErrorKind {
    let e = io::load_map(path).unwrap_err();
    assert_eq!(e.file, path, "the error names the file");
    e.kind
}

#[test]
fn bad_files_are_typed_errors_that_name_the_file() {
    assert!(matches!(
        kind_of(&tmp("does-not-exist.png")),
        MapErrorKind::Io { .. }
    ));
    let dir = tmp("a-directory.png");
    std::fs::create_dir_all(&dir).unwrap();
    assert!(matches!(kind_of(&dir), MapErrorKind::Io { .. }));
    std::fs::write(tmp("empty.png"), b"").unwrap();
    assert!(matches!(
        kind_of(&tmp("empty.png")),
        MapErrorKind::EmptyFile
    ));
    let png = io::encode_png(&sample_grid()).unwrap();
    std::fs::write(tmp("trunc.png"), &png[..png.len() / 2]).unwrap();
    assert!(matches!(kind_of(&tmp("trunc.png")), MapErrorKind::Image(_)));
    std::fs::write(tmp("bad.pgm"), b"P5\n3 x\n255\nabc").unwrap();
    assert!(matches!(kind_of(&tmp("bad.pgm")), MapErrorKind::Image(_)));
    std::fs::write(tmp("huge.pgm"), b"P5\n100000 100000\n255\n\0").unwrap();
    assert!(matches!(
        kind_of(&tmp("huge.pgm")),
        MapErrorKind::Grid(_) | MapErrorKind::Image(_)
    ));
    std::fs::write(tmp("x.txt"), b"hello").unwrap();
    assert!(matches!(
        kind_of(&tmp("x.txt")),
        MapErrorKind::UnknownFormat { .. }
    ));

    std::fs::write(
        tmp("rows.map"),
        "type octile\nheight 3\nwidth 2\nmap\n..\n..\n",
    )
    .unwrap();
    assert!(matches!(
        kind_of(&tmp("rows.map")),
        MapErrorKind::SizeMismatch { .. }
    ));
    std::fs::write(
        tmp("width.map"),
        "type octile\nheight 2\nwidth 2\nmap\n..\n...\n",
    )
    .unwrap();
    assert!(matches!(
        kind_of(&tmp("width.map")),
        MapErrorKind::Syntax { line: 6, .. }
    ));
    std::fs::write(tmp("char.map"), "type octile\nheight 1\nwidth 2\nmap\n.x\n").unwrap();
    let k = kind_of(&tmp("char.map"));
    assert!(
        matches!(&k, MapErrorKind::Syntax { line: 5, message } if message.contains("'x'")),
        "{k}"
    );
    std::fs::write(
        tmp("big.map"),
        "type octile\nheight 100000\nwidth 100000\nmap\n",
    )
    .unwrap();
    assert!(matches!(kind_of(&tmp("big.map")), MapErrorKind::Grid(_)));

    std::fs::write(tmp("missing.yaml"), "image: a.pgm\nresolution: 0.05\n").unwrap();
    let k = kind_of(&tmp("missing.yaml"));
    assert!(k.to_string().contains("missing field"), "{k}");
    std::fs::write(tmp("typed.yaml"), "image: a.pgm\nresolution: fast\norigin: [0,0,0]\noccupied_thresh: 0.6\nfree_thresh: 0.2\nnegate: 0\n").unwrap();
    assert!(
        kind_of(&tmp("typed.yaml"))
            .to_string()
            .contains("resolution")
    );
    std::fs::write(tmp("noimg.yaml"), "image: nowhere.pgm\nresolution: 0.05\norigin: [0,0,0]\noccupied_thresh: 0.6\nfree_thresh: 0.2\nnegate: 0\n").unwrap();
    let k = kind_of(&tmp("noimg.yaml"));
    assert!(
        matches!(&k, MapErrorKind::Referenced(inner) if inner.file.ends_with("nowhere.pgm")),
        "{k}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn no_parser_panics_on_arbitrary_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..512)) {
        let _ = io::parse_image(&bytes);
        let _ = io::parse_movingai_map(&bytes);
        let _ = io::parse_scen(&bytes);
        let _ = io::parse_ros_yaml(&bytes);
    }

    #[test]
    fn no_parser_panics_on_mutated_valid_files(flips in proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..8), cut in any::<prop::sample::Index>()) {
        let g = OccupancyGrid::from_fn(9, 5, |r, c| (r + c) % 3 == 0).unwrap();
        let files: Vec<Vec<u8>> = vec![
            io::encode_png(&g).unwrap(),
            format!("P5\n9 5\n255\n{}", "\u{0}".repeat(45)).into_bytes(),
            io::format_movingai_map(&g).into_bytes(),
            b"version 1\n0\tm.map\t9\t5\t1\t1\t3\t3\t2.8\n".to_vec(),
            b"image: m.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n".to_vec(),
        ];
        for mut f in files {
            for (i, v) in &flips {
                let k = i.index(f.len());
                f[k] = *v;
            }
            f.truncate(cut.index(f.len() + 1));
            let _ = io::parse_image(&f);
            let _ = io::parse_movingai_map(&f);
            let _ = io::parse_scen(&f);
            let _ = io::parse_ros_yaml(&f);
        }
    }
}

#[test]
fn masks_round_trip_and_bad_masks_are_errors() {
    let m = cnrrt_grid::Mask::from_fn(7, 5, |r, c| (r + c) % 3 == 0).unwrap();
    let png = m.encode_png().unwrap();
    assert_eq!(cnrrt_grid::Mask::parse_image(&png).unwrap(), m);
    assert!(cnrrt_grid::Mask::parse_image(b"not an image").is_err());
    assert!(cnrrt_grid::Mask::from_values(3, 3, vec![true; 8]).is_err());
    let err = cnrrt_grid::Mask::load("/nonexistent/mask.png").unwrap_err();
    assert!(err.to_string().contains("mask.png"));
}

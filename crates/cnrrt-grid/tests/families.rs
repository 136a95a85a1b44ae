//! The committed evaluation families (fixtures/families) regenerate exactly from their seeds,
//! and every query meets the generator's contract, checked with independent tools.
use cnrrt_core::{Point, Validity};
use cnrrt_grid::families::{Family, FamilyScenario, city_crop, generate_family_map};
use cnrrt_grid::generate::GeneratorOptions;
use cnrrt_grid::scenarios::{load_scenarios, scenarios_to_json};
use cnrrt_grid::{Regions, io};
use std::path::PathBuf;

fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

const FAMILIES: [Family; 5] = [
    Family::ThinWalls,
    Family::Maze,
    Family::Curved,
    Family::Rooms,
    Family::CityCrop,
];

#[test]
fn committed_families_regenerate_exactly() {
    let root = fixtures();
    let cities: Vec<_> = ["Boston_0_256.map", "Paris_0_256.map"]
        .iter()
        .map(|c| io::load_map(root.join("movingai").join(c)).unwrap())
        .collect();
    let options = GeneratorOptions::default();
    for family in FAMILIES {
        let dir = root.join("families").join(family.name());
        let text = std::fs::read_to_string(dir.join("scenarios.json")).unwrap();
        let committed: Vec<FamilyScenario> = load_scenarios(dir.join("scenarios.json")).unwrap();
        assert_eq!(committed.len(), 20, "{family}");
        let mut regenerated = Vec::new();
        for s in &committed {
            let map = match family {
                Family::CityCrop => {
                    city_crop(&cities[s.seed as usize % cities.len()], s.seed, &options)
                }
                f => generate_family_map(f, s.seed, &options),
            }
            .unwrap();
            let bytes = std::fs::read(dir.join(&s.map)).unwrap();
            assert_eq!(
                io::parse_image(&bytes).unwrap(),
                map.raw,
                "{family} {}",
                s.map
            );
            assert_eq!(
                io::encode_png(&map.raw).unwrap(),
                bytes,
                "{family} {}",
                s.map
            );
            regenerated.push(map.scenario(s.map.clone()));
        }
        assert_eq!(&regenerated, &committed, "{family}");
        assert_eq!(scenarios_to_json(&regenerated), text, "{family}");
    }
}

#[test]
fn committed_queries_meet_the_contract() {
    let root = fixtures();
    let opts = GeneratorOptions::default();
    for family in FAMILIES {
        let dir = root.join("families").join(family.name());
        let scenarios: Vec<FamilyScenario> = load_scenarios(dir.join("scenarios.json")).unwrap();
        for s in scenarios {
            let raw = io::load_map(dir.join(&s.map)).unwrap();
            let planning = raw.inflate(s.margin).unwrap();
            let (start, goal) = (
                Point::new(s.start[0], s.start[1]),
                Point::new(s.goal[0], s.goal[1]),
            );
            assert!(planning.is_valid_point(&start) && planning.is_valid_point(&goal));
            let cell = |p: &Point| (p.y as usize, p.x as usize);
            assert!(Regions::new(&planning).connected(cell(&start), cell(&goal)));
            assert!((goal - start).norm() >= opts.min_distance);
            assert!(
                !planning.is_valid_segment(&start, &goal),
                "{family} {}",
                s.map
            );
        }
    }
}

#[test]
fn unusable_options_are_typed_errors_not_panics() {
    let city = cnrrt_grid::OccupancyGrid::new(300, 300).unwrap();
    for bad in [
        GeneratorOptions {
            width: 0,
            ..Default::default()
        },
        GeneratorOptions {
            height: 3,
            ..Default::default()
        },
        GeneratorOptions {
            margin: f64::NAN,
            ..Default::default()
        },
        GeneratorOptions {
            min_distance: -1.0,
            ..Default::default()
        },
    ] {
        for family in Family::SYNTHETIC {
            assert!(
                generate_family_map(family, 1, &bad).is_err(),
                "{family} {bad:?}"
            );
        }
        assert!(city_crop(&city, 1, &bad).is_err(), "{bad:?}");
    }
}

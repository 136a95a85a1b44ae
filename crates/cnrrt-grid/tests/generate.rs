//! The procedural maps: the committed benchmark set regenerates byte for byte, and every
//! generated query meets its contract (valid, reachable, far apart, not in direct sight).
use cnrrt_core::{Point, SeededRng, Validity};
use cnrrt_grid::generate::{
    Density, GeneratorOptions, Scenario, benchmark_set, generate_map, sample_pairs,
};
use cnrrt_grid::scenarios::{load_scenarios, scenarios_to_json};
use cnrrt_grid::{OccupancyGrid, Regions, io};
use std::path::PathBuf;

fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/maps")
}

fn cell(p: &Point) -> (usize, usize) {
    (p.y as usize, p.x as usize)
}

#[test]
fn committed_benchmark_set_regenerates_byte_for_byte() {
    let dir = fixtures();
    let options = GeneratorOptions::default();
    let mut scenarios = Vec::new();
    for (density, seed, name) in benchmark_set() {
        let map = generate_map(density, seed, &options).unwrap();
        let committed = std::fs::read(dir.join(&name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        let decoded = io::parse_image(&committed).unwrap();
        assert_eq!(
            decoded, map.raw,
            "{name}: the cells differ from seed {seed}"
        );
        assert_eq!(
            io::encode_png(&map.raw).unwrap(),
            committed,
            "{name}: PNG bytes differ"
        );
        scenarios.push(map.scenario(name));
    }
    let committed = std::fs::read_to_string(dir.join("scenarios.json")).unwrap();
    assert_eq!(scenarios_to_json(&scenarios), committed);
    let parsed: Vec<Scenario> = load_scenarios(dir.join("scenarios.json")).unwrap();
    assert_eq!(parsed, scenarios);
    let per_density = |d: Density| parsed.iter().filter(|s| s.density == d).count();
    assert_eq!(Density::ALL.map(per_density), [6, 6, 6]);
}

/// The contract of one query, checked with independent tools: the map file as loaded from
/// disk, the grid's own inflation, a flood fill, and the segment rule.
fn assert_query_contract(raw: &OccupancyGrid, start: Point, goal: Point, opts: &GeneratorOptions) {
    let planning = raw.inflate(opts.margin).unwrap();
    assert!(planning.is_valid_point(&start), "start {start:?} invalid");
    assert!(planning.is_valid_point(&goal), "goal {goal:?} invalid");
    assert!(
        Regions::new(&planning).connected(cell(&start), cell(&goal)),
        "unreachable"
    );
    assert!((goal - start).norm() >= opts.min_distance);
    assert!(!planning.is_valid_segment(&start, &goal), "in direct sight");
}

#[test]
fn every_fixture_query_meets_the_contract() {
    let dir = fixtures();
    let scenarios: Vec<Scenario> = load_scenarios(dir.join("scenarios.json")).unwrap();
    let opts = GeneratorOptions::default();
    for s in &scenarios {
        let raw = io::load_map(dir.join(&s.map)).unwrap();
        assert_eq!((raw.width(), raw.height()), (224, 224));
        let (start, goal) = (
            Point::new(s.start[0], s.start[1]),
            Point::new(s.goal[0], s.goal[1]),
        );
        assert_eq!(s.margin, opts.margin);
        assert_query_contract(&raw, start, goal, &opts);
    }
}

#[test]
fn densities_are_ordered_and_seeds_differ() {
    let opts = GeneratorOptions::default();
    let mean_fraction = |d: Density| {
        (0..8u64)
            .map(|s| {
                generate_map(d, 1000 + s, &opts)
                    .unwrap()
                    .raw
                    .occupied_fraction()
            })
            .sum::<f64>()
            / 8.0
    };
    let [s, m, h] = Density::ALL.map(mean_fraction);
    assert!(
        s < m && m < h,
        "occupied fractions {s} {m} {h} are not increasing"
    );
    let a = generate_map(Density::Hard, 1, &opts).unwrap();
    let b = generate_map(Density::Hard, 2, &opts).unwrap();
    assert_ne!(a.raw, b.raw);
    let c = generate_map(Density::Medium, 1, &opts).unwrap();
    assert_ne!(a.raw, c.raw, "densities with the same seed share a stream");
}

#[test]
fn many_generated_queries_meet_the_contract() {
    let opts = GeneratorOptions::default();
    for density in Density::ALL {
        for seed in 0..12u64 {
            let map = generate_map(density, seed, &opts).unwrap();
            assert_query_contract(&map.raw, map.start, map.goal, &opts);
            let pairs = sample_pairs(&map.planning, 10, &opts, &mut SeededRng::new(seed));
            assert_eq!(pairs.len(), 10, "{density} seed {seed}");
            for (s, g) in pairs {
                assert_query_contract(&map.raw, s, g, &opts);
            }
        }
    }
}

#[test]
fn bad_options_are_typed_errors() {
    let mut o = GeneratorOptions {
        margin: f64::NAN,
        ..Default::default()
    };
    assert!(generate_map(Density::Sparse, 0, &o).is_err());
    o.margin = 2.0;
    o.width = 3;
    assert!(generate_map(Density::Sparse, 0, &o).is_err());
    // An impossible distance is a clean error, not a hang.
    let far = GeneratorOptions {
        min_distance: 1e6,
        ..Default::default()
    };
    let err = generate_map(Density::Hard, 0, &far).unwrap_err();
    assert!(err.to_string().contains("1000000"), "{err}");
    assert!("dense".parse::<Density>().is_err());
}

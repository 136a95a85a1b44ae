//! Inflation equals the brute-force definition of docs/conventions.md ("Inflation").
use cnrrt_grid::{GridError, OccupancyGrid, squared_distance_transform};
use proptest::prelude::*;

fn brute_force_inflate(raw: &OccupancyGrid, margin: f64) -> OccupancyGrid {
    let occupied: Vec<(i64, i64)> = (0..raw.height())
        .flat_map(|r| (0..raw.width()).map(move |c| (r, c)))
        .filter(|&(r, c)| raw.get(r, c) == Some(true))
        .map(|(r, c)| (r as i64, c as i64))
        .collect();
    OccupancyGrid::from_fn(raw.width(), raw.height(), |r, c| {
        occupied.iter().any(|&(or, oc)| {
            let (dr, dc) = ((r as i64 - or) as f64, (c as i64 - oc) as f64);
            (dr * dr + dc * dc).sqrt() <= margin
        })
    })
    .unwrap()
}

fn grid_strategy() -> impl Strategy<Value = OccupancyGrid> {
    (1usize..24, 1usize..24, 0.0f64..0.3).prop_flat_map(|(w, h, density)| {
        proptest::collection::vec(proptest::bool::weighted(density.max(0.001)), w * h)
            .prop_map(move |cells| OccupancyGrid::from_cells(w, h, cells).unwrap())
    })
}

fn margin_strategy() -> impl Strategy<Value = f64> {
    prop_oneof![
        0.0f64..8.0,
        // radii that land exactly on lattice distances: √k, and integers
        (0u32..40).prop_map(|k| (k as f64).sqrt()),
        (0u32..6).prop_map(f64::from),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn inflation_equals_brute_force(raw in grid_strategy(), margin in margin_strategy()) {
        let fast = raw.inflate(margin).unwrap();
        let slow = brute_force_inflate(&raw, margin);
        prop_assert_eq!(fast, slow);
    }

    #[test]
    fn distance_transform_equals_brute_force(raw in grid_strategy()) {
        let d2 = squared_distance_transform(&raw);
        let occupied: Vec<(i64, i64)> = (0..raw.height() as i64)
            .flat_map(|r| (0..raw.width() as i64).map(move |c| (r, c)))
            .filter(|&(r, c)| raw.get(r as usize, c as usize) == Some(true))
            .collect();
        for r in 0..raw.height() {
            for c in 0..raw.width() {
                let expected = occupied.iter()
                    .map(|&(or, oc)| ((r as i64 - or).pow(2) + (c as i64 - oc).pow(2)) as u64)
                    .min()
                    .unwrap_or(u64::MAX / 4);
                prop_assert_eq!(d2[r * raw.width() + c], expected, "cell ({}, {})", r, c);
            }
        }
    }

    #[test]
    fn inflation_is_monotone_in_the_margin(raw in grid_strategy(), a in 0.0f64..6.0, b in 0.0f64..6.0) {
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        let small = raw.inflate(lo).unwrap();
        let large = raw.inflate(hi).unwrap();
        for (s, l) in small.cells().iter().zip(large.cells()) {
            prop_assert!(!s || *l);
        }
    }
}

#[test]
fn zero_margin_is_identity_and_bad_margins_are_errors() {
    let raw = OccupancyGrid::from_ascii("#..\n...\n..#").unwrap();
    assert_eq!(raw.inflate(0.0).unwrap(), raw);
    for bad in [-0.1, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(matches!(raw.inflate(bad), Err(GridError::InvalidMargin(_))));
    }
    // a huge but finite margin fills the map
    assert_eq!(raw.inflate(1e9).unwrap().occupied_count(), 9);
}

#[test]
fn large_map_inflates_like_brute_force_around_a_few_obstacles() {
    let raw = OccupancyGrid::from_fn(300, 200, |r, c| (r * 7 + c * 13) % 997 == 0).unwrap();
    assert_eq!(raw.inflate(4.5).unwrap(), brute_force_inflate(&raw, 4.5));
}

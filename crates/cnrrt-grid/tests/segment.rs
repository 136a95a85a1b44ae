//! Segment validity equals an independent brute-force reference: every cell's closed square
//! tested against the closed segment with exact integer arithmetic.
use cnrrt_core::{Point, Validity};
use cnrrt_grid::{OccupancyGrid, segment_cells};
use proptest::prelude::*;

/// Coordinates are multiples of 1/8; scaled by 16 they and every cell boundary (half-integers)
/// are integers, so the reference below is exact.
const SCALE: f64 = 16.0;

fn scaled(v: f64) -> i64 {
    let s = v * SCALE;
    assert_eq!(
        s.fract(),
        0.0,
        "test coordinate {v} is not a multiple of 1/16"
    );
    s as i64
}

/// Separating-axis test of the closed segment against the closed square of cell (r, c).
fn touches(a: (i64, i64), b: (i64, i64), r: i64, c: i64) -> bool {
    let half = (SCALE / 2.0) as i64;
    let (lx, hx) = (c * SCALE as i64 - half, c * SCALE as i64 + half);
    let (ly, hy) = (r * SCALE as i64 - half, r * SCALE as i64 + half);
    if a.0.max(b.0) < lx || a.0.min(b.0) > hx || a.1.max(b.1) < ly || a.1.min(b.1) > hy {
        return false;
    }
    let side = |px: i64, py: i64| {
        ((b.0 - a.0) as i128 * (py - a.1) as i128 - (b.1 - a.1) as i128 * (px - a.0) as i128)
            .signum()
    };
    let s = [side(lx, ly), side(lx, hy), side(hx, ly), side(hx, hy)];
    !(s.iter().all(|&v| v > 0) || s.iter().all(|&v| v < 0))
}

fn brute_force_cells(a: &Point, b: &Point) -> Vec<(i64, i64)> {
    let (sa, sb) = ((scaled(a.x), scaled(a.y)), (scaled(b.x), scaled(b.y)));
    let (r0, r1) = (
        a.y.min(b.y).floor() as i64 - 1,
        a.y.max(b.y).ceil() as i64 + 1,
    );
    let (c0, c1) = (
        a.x.min(b.x).floor() as i64 - 1,
        a.x.max(b.x).ceil() as i64 + 1,
    );
    let mut out = Vec::new();
    for r in r0..=r1 {
        for c in c0..=c1 {
            if touches(sa, sb, r, c) {
                out.push((r, c));
            }
        }
    }
    out
}

fn brute_force_point_valid(grid: &OccupancyGrid, p: &Point) -> bool {
    // cell c with c − 0.5 ≤ x < c + 0.5, in exact scaled integers
    let cell = |v: f64| (scaled(v) + (SCALE / 2.0) as i64).div_euclid(SCALE as i64);
    let (r, c) = (cell(p.y), cell(p.x));
    r >= 0
        && c >= 0
        && (r as usize) < grid.height()
        && (c as usize) < grid.width()
        && grid.get(r as usize, c as usize) == Some(false)
}

fn brute_force_segment_valid(grid: &OccupancyGrid, a: &Point, b: &Point) -> bool {
    brute_force_point_valid(grid, a)
        && brute_force_point_valid(grid, b)
        && brute_force_cells(a, b)
            .iter()
            .all(|&(r, c)| !grid.is_occupied(r as isize, c as isize))
}

fn sorted(mut v: Vec<(i64, i64)>) -> Vec<(i64, i64)> {
    v.sort_unstable();
    v
}

/// Points on a 1/8 lattice, with extra weight on cell centres, cell boundaries (half-integers)
/// and lattice corners, inside and slightly outside a 16×16 map.
fn coord() -> impl Strategy<Value = f64> {
    prop_oneof![
        (-8i64..=136).prop_map(|k| k as f64 / 8.0 - 0.5),
        (-1i64..=16).prop_map(|k| k as f64 + 0.5),
        (-1i64..=16).prop_map(|k| k as f64),
    ]
}

fn point() -> impl Strategy<Value = Point> {
    (coord(), coord()).prop_map(|(x, y)| Point::new(x, y))
}

fn grid() -> impl Strategy<Value = OccupancyGrid> {
    proptest::collection::vec(proptest::bool::weighted(0.08), 16 * 16)
        .prop_map(|cells| OccupancyGrid::from_cells(16, 16, cells).unwrap())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn touched_cells_equal_brute_force(a in point(), b in point()) {
        prop_assert_eq!(sorted(segment_cells(&a, &b)), brute_force_cells(&a, &b), "{:?} -> {:?}", a, b);
    }

    #[test]
    fn segment_validity_equals_brute_force(g in grid(), a in point(), b in point()) {
        prop_assert_eq!(g.is_valid_segment(&a, &b), brute_force_segment_valid(&g, &a, &b), "{:?} -> {:?}", a, b);
        prop_assert_eq!(g.is_valid_point(&a), brute_force_point_valid(&g, &a));
    }

    #[test]
    fn validity_is_symmetric(g in grid(), a in point(), b in point()) {
        prop_assert_eq!(g.is_valid_segment(&a, &b), g.is_valid_segment(&b, &a));
    }
}

#[test]
fn lattice_corner_blocks_a_diagonal_between_two_diagonal_obstacles() {
    // The diagonal from (0,0) to (2,2) passes exactly through the corner shared by the four
    // cells around (0.5, 0.5); with (0,1) occupied it must be invalid.
    let g = OccupancyGrid::from_ascii(".#.\n...\n...").unwrap();
    assert!(!g.is_valid_segment(&Point::new(0.0, 0.0), &Point::new(2.0, 2.0)));
    // shifted a hair off the corner on the free side it is valid
    assert!(g.is_valid_segment(&Point::new(0.0, 0.1), &Point::new(1.9, 2.0)));
}

#[test]
fn long_segments_in_general_position_match_brute_force() {
    let g = OccupancyGrid::new(224, 224).unwrap();
    let a = Point::new(0.25, 0.125);
    let b = Point::new(223.125, 222.875);
    assert!(g.is_valid_segment(&a, &b));
    assert_eq!(sorted(segment_cells(&a, &b)), brute_force_cells(&a, &b));
    let b = Point::new(223.0, 223.0);
    let a = Point::new(0.0, 0.0);
    assert_eq!(sorted(segment_cells(&a, &b)), brute_force_cells(&a, &b));
}

#[test]
fn arbitrary_floats_agree_with_a_robust_reference() {
    // Random non-dyadic coordinates: compare touched cells against a separating-axis test with
    // an adaptive-precision orientation predicate (different algorithm, exact predicate).
    use cnrrt_grid::reference::segment_touches_cell;
    let mut state = 12345u64;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..3000 {
        let a = Point::new(next() * 20.0 - 0.5, next() * 20.0 - 0.5);
        let b = Point::new(next() * 20.0 - 0.5, next() * 20.0 - 0.5);
        let mut expected = Vec::new();
        for r in -1..=21i64 {
            for c in -1..=21i64 {
                if segment_touches_cell(&a, &b, r, c) {
                    expected.push((r, c));
                }
            }
        }
        assert_eq!(sorted(segment_cells(&a, &b)), expected, "{a:?} -> {b:?}");
    }
}

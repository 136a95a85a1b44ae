//! `Regions` against a search that uses the segment rule itself: moves to any cell within
//! two rows and columns whose straight segment is valid.
use cnrrt_core::Validity;
use cnrrt_grid::{OccupancyGrid, Regions};
use proptest::prelude::*;

fn reachable_by_segments(g: &OccupancyGrid, from: (usize, usize)) -> Vec<bool> {
    let (w, h) = (g.width(), g.height());
    let mut seen = vec![false; w * h];
    let mut stack = vec![from];
    seen[from.0 * w + from.1] = true;
    while let Some((r, c)) = stack.pop() {
        let a = OccupancyGrid::cell_center(r, c);
        for dr in -2isize..=2 {
            for dc in -2isize..=2 {
                let (rr, cc) = (r as isize + dr, c as isize + dc);
                if rr < 0 || cc < 0 || rr >= h as isize || cc >= w as isize {
                    continue;
                }
                let (rr, cc) = (rr as usize, cc as usize);
                let b = OccupancyGrid::cell_center(rr, cc);
                if !seen[rr * w + cc] && g.is_valid_segment(&a, &b) {
                    seen[rr * w + cc] = true;
                    stack.push((rr, cc));
                }
            }
        }
    }
    seen
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn regions_equal_reachability_by_valid_segments(
        (w, h) in (1usize..18, 1usize..18),
        bits in proptest::collection::vec(proptest::bool::weighted(0.35), 18 * 18),
    ) {
        let g = OccupancyGrid::from_cells(w, h, bits[..w * h].to_vec()).unwrap();
        let regions = Regions::new(&g);
        let free: Vec<(usize, usize)> = (0..h).flat_map(|r| (0..w).map(move |c| (r, c)))
            .filter(|&(r, c)| g.get(r, c) == Some(false)).collect();
        if let Some(&from) = free.first() {
            let seen = reachable_by_segments(&g, from);
            for &cell in &free {
                prop_assert_eq!(regions.connected(from, cell), seen[cell.0 * w + cell.1], "{:?}", cell);
            }
        }
        let total: usize = (0..regions.count()).map(|l| regions.size(l)).sum();
        prop_assert_eq!(total, free.len());
    }
}

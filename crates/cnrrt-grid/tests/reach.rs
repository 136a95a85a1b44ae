//! `Regions` against a search that uses the segment rule itself: moves to any cell within
//! two rows and columns whose straight segment is valid.
use cnrrt_core::Validity;
use cnrrt_grid::{
    OCTILE_DIAGONAL, OCTILE_STRAIGHT, OccupancyGrid, Regions, UNREACHED, grid_octile_field,
    grid_step_field, grid_steps,
};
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

/// Fewest 4-connected steps by relaxing every free cell until nothing changes (Bellman–Ford),
/// an independent reference for the breadth-first `grid_steps` and `grid_step_field`. Walks
/// begin at `from` even when it is occupied (the field's rule); they pass only free cells.
fn steps_by_relaxation(g: &OccupancyGrid, from: (usize, usize)) -> Vec<Option<usize>> {
    let (w, h) = (g.width(), g.height());
    let free = |r: usize, c: usize| g.get(r, c) == Some(false);
    let mut d: Vec<Option<usize>> = vec![None; w * h];
    d[from.0 * w + from.1] = Some(0);
    loop {
        let mut changed = false;
        for r in 0..h {
            for c in 0..w {
                if !free(r, c) {
                    continue;
                }
                let around = [
                    (r.wrapping_sub(1), c),
                    (r + 1, c),
                    (r, c.wrapping_sub(1)),
                    (r, c + 1),
                ];
                let best = around
                    .iter()
                    .filter(|&&(rr, cc)| rr < h && cc < w && (free(rr, cc) || (rr, cc) == from))
                    .filter_map(|&(rr, cc)| d[rr * w + cc])
                    .min();
                if let Some(b) = best
                    && d[r * w + c].is_none_or(|x| b + 1 < x)
                {
                    d[r * w + c] = Some(b + 1);
                    changed = true;
                }
            }
        }
        if !changed {
            return d;
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn grid_steps_and_the_step_field_equal_relaxation_and_agree_with_regions(
        (w, h) in (1usize..16, 1usize..16),
        bits in proptest::collection::vec(proptest::bool::weighted(0.35), 16 * 16),
        from in (0usize..16, 0usize..16),
    ) {
        let g = OccupancyGrid::from_cells(w, h, bits[..w * h].to_vec()).unwrap();
        let from = (from.0 % h, from.1 % w);
        let regions = Regions::new(&g);
        let walks = steps_by_relaxation(&g, from);
        // grid_steps needs a free start; the field starts from any cell.
        let reference = if g.get(from.0, from.1) == Some(false) {
            walks.clone()
        } else {
            vec![None; w * h]
        };
        let field = grid_step_field(&g, from);
        for r in 0..h {
            for c in 0..w {
                let i = r * w + c;
                let counted = (field[i] != UNREACHED).then_some(field[i] as usize);
                prop_assert_eq!(counted, walks[i], "field to {:?}", (r, c));
                let steps = grid_steps(&g, from, (r, c));
                prop_assert_eq!(steps, reference[r * w + c], "to {:?}", (r, c));
                prop_assert_eq!(steps.is_some(), regions.connected(from, (r, c)));
                if let Some(s) = steps {
                    prop_assert!(s >= from.0.abs_diff(r) + from.1.abs_diff(c));
                }
            }
        }
        prop_assert_eq!(grid_steps(&g, from, (h, 0)), None);
        prop_assert!(grid_step_field(&g, (h, 0)).iter().all(|&s| s == UNREACHED));
    }
}

/// Least 8-connected walk costs by relaxation (Bellman–Ford), a step allowed when the
/// segment between the two cell centres is valid by the segment rule itself: the reference
/// for `grid_octile_field`, which tests a diagonal's two side cells instead. Walks begin at
/// `from` even when it is occupied; they pass only free cells.
fn octile_by_relaxation(g: &OccupancyGrid, from: (usize, usize)) -> Vec<Option<u32>> {
    let (w, h) = (g.width(), g.height());
    // The start's own cell does not block its first step (the field's rule): test the
    // segments on a copy where it is free. No shorter walk passes through it again.
    let mut cells = g.cells().to_vec();
    cells[from.0 * w + from.1] = false;
    let open = OccupancyGrid::from_cells(w, h, cells).unwrap();
    let mut d: Vec<Option<u32>> = vec![None; w * h];
    d[from.0 * w + from.1] = Some(0);
    loop {
        let mut changed = false;
        for r in 0..h {
            for c in 0..w {
                if g.get(r, c) != Some(false) {
                    continue;
                }
                let b = OccupancyGrid::cell_center(r, c);
                let mut best: Option<u32> = None;
                for dr in -1isize..=1 {
                    for dc in -1isize..=1 {
                        let (rr, cc) = (r as isize + dr, c as isize + dc);
                        if (dr, dc) == (0, 0) || rr < 0 || cc < 0 {
                            continue;
                        }
                        let (rr, cc) = (rr as usize, cc as usize);
                        let Some(Some(x)) = (rr < h && cc < w).then(|| d[rr * w + cc]) else {
                            continue;
                        };
                        let a = OccupancyGrid::cell_center(rr, cc);
                        if open.is_valid_segment(&a, &b) {
                            let step = if dr != 0 && dc != 0 {
                                OCTILE_DIAGONAL
                            } else {
                                OCTILE_STRAIGHT
                            };
                            best = Some(best.map_or(x + step, |y: u32| y.min(x + step)));
                        }
                    }
                }
                if let Some(b) = best
                    && d[r * w + c].is_none_or(|x| b < x)
                {
                    d[r * w + c] = Some(b);
                    changed = true;
                }
            }
        }
        if !changed {
            return d;
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn the_octile_field_equals_relaxation_by_the_segment_rule(
        (w, h) in (1usize..16, 1usize..16),
        bits in proptest::collection::vec(proptest::bool::weighted(0.35), 16 * 16),
        from in (0usize..16, 0usize..16),
    ) {
        let g = OccupancyGrid::from_cells(w, h, bits[..w * h].to_vec()).unwrap();
        let from = (from.0 % h, from.1 % w);
        let walks = octile_by_relaxation(&g, from);
        let field = grid_octile_field(&g, from);
        let steps = grid_step_field(&g, from);
        for r in 0..h {
            for c in 0..w {
                let i = r * w + c;
                let cost = (field[i] != UNREACHED).then_some(field[i]);
                prop_assert_eq!(cost, walks[i], "to {:?}", (r, c));
                // The same cells are reached as by 4-connected walks, never at more cost
                // than those, nor less than the octile distance.
                prop_assert_eq!(cost.is_some(), steps[i] != UNREACHED);
                if let Some(x) = cost {
                    prop_assert!(x <= steps[i] * OCTILE_STRAIGHT);
                    let (dr, dc) = (from.0.abs_diff(r) as u32, from.1.abs_diff(c) as u32);
                    let straight = dr.max(dc) - dr.min(dc);
                    prop_assert!(x >= straight * OCTILE_STRAIGHT + dr.min(dc) * OCTILE_DIAGONAL);
                }
            }
        }
        prop_assert!(grid_octile_field(&g, (h, 0)).iter().all(|&s| s == UNREACHED));
    }
}

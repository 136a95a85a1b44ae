//! The generator's convex obstacle shapes rasterise convex and its concave ones do not, judged
//! by this crate's exact hull (the generator lives in cnrrt-grid, below the hull's crate).
use cnrrt_core::{Point, SeededRng};
use cnrrt_corners::ConvexHull;
use cnrrt_grid::OccupancyGrid;
use cnrrt_grid::generate::{Shape, draw_shape};
use std::f64::consts::PI;

/// Free cells whose centres lie in the convex hull of the occupied cells' centres: none for a
/// rasterised convex shape (its hull lies inside the polygon), some for a concave one.
fn concavity(grid: &OccupancyGrid) -> usize {
    let occupied: Vec<Point> = (0..grid.height())
        .flat_map(|r| (0..grid.width()).map(move |c| (r, c)))
        .filter(|&(r, c)| grid.get(r, c) == Some(true))
        .map(|(r, c)| OccupancyGrid::cell_center(r, c))
        .collect();
    let hull = ConvexHull::new(&occupied);
    (0..grid.height())
        .flat_map(|r| (0..grid.width()).map(move |c| (r, c)))
        .filter(|&(r, c)| grid.get(r, c) == Some(false))
        .filter(|&(r, c)| hull.contains(&OccupancyGrid::cell_center(r, c)))
        .count()
}

#[test]
fn convex_shapes_are_convex_and_concave_shapes_are_not() {
    let mut rng = SeededRng::new(9);
    for trial in 0..20 {
        for shape in Shape::ALL {
            let mut grid = OccupancyGrid::new(64, 64).unwrap();
            let size = rng.uniform(20.0, 36.0);
            let angle = rng.uniform(0.0, PI);
            draw_shape(
                &mut grid,
                shape,
                size,
                Point::new(32.0, 32.0),
                angle,
                &mut rng,
            );
            assert!(
                grid.occupied_count() > 20,
                "{shape:?} trial {trial} is tiny"
            );
            let holes = concavity(&grid);
            if shape.is_convex() {
                assert_eq!(holes, 0, "convex {shape:?} trial {trial}");
            } else {
                assert!(holes > 0, "concave {shape:?} trial {trial}");
            }
        }
    }
}

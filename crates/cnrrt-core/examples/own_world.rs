//! cnrrt-core alone, with your own collision checker: RRT* around a disc obstacle.
use cnrrt_core::{Bounds, Point, Problem, RrtStar, RrtStarConfig, Uniform, Validity};

/// A 100 x 100 world with one disc obstacle; a segment is valid if it stays clear of it.
struct DiscWorld {
    centre: Point,
    radius: f64,
}

impl Validity for DiscWorld {
    fn is_valid_point(&self, p: &Point) -> bool {
        (p - self.centre).norm() > self.radius
    }
    fn is_valid_segment(&self, a: &Point, b: &Point) -> bool {
        // Distance from the centre to the segment.
        let ab = b - a;
        let t = ((self.centre - a).dot(&ab) / ab.norm_squared().max(1e-12)).clamp(0.0, 1.0);
        (a + ab * t - self.centre).norm() > self.radius
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let world = DiscWorld {
        centre: Point::new(50.0, 50.0),
        radius: 20.0,
    };
    let bounds = Bounds::new(Point::new(0.0, 0.0), Point::new(100.0, 100.0))?;
    let problem = Problem::new(Point::new(5.0, 50.0), Point::new(95.0, 50.0), bounds)?;
    let planner = RrtStar::new(RrtStarConfig {
        max_iterations: 3000,
        ..RrtStarConfig::paper()
    })?;
    let solution = planner.plan(&problem, &world, &Uniform, 7)?;
    assert!(solution.is_success() && world.is_valid_path(&solution.path));
    println!(
        "length {:.1} through {} waypoints",
        solution.length,
        solution.path.len()
    );
    Ok(())
}

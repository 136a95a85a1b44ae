//! The facade in a few lines: load a map, plan with Convex-Neural RRT*, print the result.
use cnrrt::core::Point;
use cnrrt::{PlannerKind, Profile, Query, grid::io};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let raw = io::load_map("fixtures/maps/hard/map1.png")?;
    let query = Query::new(raw, 2.0, Point::new(82.0, 26.0), Point::new(206.0, 116.0))?;
    let predictor = cnrrt::load_predictor(None)?; // fixtures/models/guidance.onnx, or $CNRRT_MODEL
    let kind: PlannerKind = "convex-neural-rrt-star".parse()?;
    let profile = Profile::default(); // practical; Profile::Paper for the paper's numbers
    let config = profile.config(kind, &query.problem);
    let options = profile.guided_options();
    let s = cnrrt::plan_guided(kind, &query, &predictor, &options, &config, 1)?;
    println!(
        "{kind}: success {}, length {:.1} cells, {:.1} ms",
        s.is_success(),
        s.length,
        s.elapsed.as_secs_f64() * 1e3
    );
    Ok(())
}

//! The facade in a few lines: prepare a map once, plan with Convex-Neural RRT*, print the result.
use cnrrt::Query;
use cnrrt::{Guidance, PlanOptions, PlannerKind, PreparedMap, grid::io};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // Inflation, corners and LTA*'s structures, once per map; then any number of queries.
    let map = PreparedMap::new(io::load_map("fixtures/maps/hard/map1.png")?, 2.0)?;
    let predictor = cnrrt::load_predictor(None)?; // fixtures/models/guidance.onnx, or $CNRRT_MODEL
    let kind: PlannerKind = "convex-neural-rrt-star".parse()?;
    let query = Query::from_xy([82.0, 26.0], [206.0, 116.0]);
    // The practical profile; PlanOptions::paper(seed) for the paper's algorithm and numbers.
    let options = PlanOptions::practical(1);
    let plan = map.plan(kind, &query, Guidance::Model(&predictor), &options)?;
    let s = &plan.solution;
    println!(
        "{kind}: success {}, length {:.1} cells, {:.1} ms ({} predicted corners)",
        s.is_success(),
        s.length,
        s.elapsed.as_secs_f64() * 1e3,
        plan.partition.map_or(0, |p| p.predicted.len())
    );
    Ok(())
}

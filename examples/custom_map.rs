//! The five planners on your own map.
//!
//! ```text
//! cargo run --release --example custom_map -- MAP START_X,START_Y GOAL_X,GOAL_Y [MARGIN] [SEEDS] [PROFILE]
//! cargo run --release --example custom_map -- fixtures/movingai/Berlin_0_256.map 20,20 230,230 0
//! ```
//! MAP is a PNG/PGM (dark = occupied), a ROS map_server YAML or a Moving AI `.map`; x runs
//! along columns, y along rows, in cells. Pictures go to `target/pictures/custom_map/`.
mod common;
use cnrrt::core::Point;
use std::error::Error;
use std::process::ExitCode;

fn xy(text: &str) -> Result<Point, Box<dyn Error>> {
    let (x, y) = text
        .split_once(',')
        .ok_or_else(|| format!("{text:?}: expected X,Y (two numbers)"))?;
    let num = |v: &str| -> Result<f64, Box<dyn Error>> {
        Ok(v.trim()
            .parse::<f64>()
            .map_err(|_| format!("{text:?}: expected X,Y (two numbers)"))?)
    };
    Ok(Point::new(num(x)?, num(y)?))
}

fn run(args: &[String]) -> Result<(), Box<dyn Error>> {
    let usage = "usage: custom_map MAP START_X,START_Y GOAL_X,GOAL_Y [MARGIN (2)] [SEEDS (10)] [PROFILE (practical)]";
    let [map_file, start, goal, rest @ ..] = args else {
        return Err(usage.into());
    };
    let margin = match rest.first() {
        Some(m) => m
            .parse::<f64>()
            .map_err(|_| format!("margin {m:?}: expected a number of cells"))?,
        None => cnrrt::grid::DEFAULT_MARGIN,
    };
    let seeds = match rest.get(1) {
        Some(s) => s
            .parse::<u64>()
            .map_err(|_| format!("seeds {s:?}: expected a whole number"))?,
        None => 10,
    };
    let raw = cnrrt::grid::io::load_map(map_file)?;
    let map = cnrrt::PreparedMap::new(raw, margin)?;
    let query = cnrrt::Query::new(xy(start)?, xy(goal)?);
    map.problem(&query)?; // a bad start or goal is reported before the model loads
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/pictures/custom_map");
    let profile = match rest.get(2) {
        Some(p) => p.parse()?,
        None => cnrrt::Profile::default(),
    };
    common::compare(map_file, &map, &query, seeds, profile, &out)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

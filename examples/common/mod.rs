//! What the `hard_map`, `sparse_map` and `custom_map` examples share: run the five planners
//! of the paper on one query over ten seeds under a profile (practical unless `paper` is
//! named), print a table like the paper's Table 3, and draw
//! every planner's path.
use cnrrt::Query;
use cnrrt::core::Solution;
use cnrrt::picture::{plan_picture, write_picture};
use cnrrt::{Guidance, PlanOptions, PlannerKind, PreparedMap, Profile};
use std::error::Error;
use std::path::Path;

/// The paper's five planners in its table order.
pub const PLANNERS: [PlannerKind; 5] = [
    PlannerKind::RrtStar,
    PlannerKind::NeuralRrtStar,
    PlannerKind::NeuralInformedRrtStar,
    PlannerKind::ConvexNeuralRrtStar,
    PlannerKind::LtaStar,
];

fn show(v: &[f64], digits: usize) -> String {
    cnrrt::core::mean_std(v).map_or("–".into(), |(m, s)| {
        format!("{m:.digits$} ± {s:.digits$}")
    })
}

/// The profile named on the command line (`paper` or `practical`, after the example's own
/// arguments at `position`); the practical profile when none is named.
#[allow(dead_code)] // custom_map reads its own arguments
pub fn profile_arg(position: usize) -> Result<Profile, Box<dyn Error>> {
    Ok(match std::env::args().nth(position) {
        Some(name) => name.parse()?,
        None => Profile::default(),
    })
}

/// Runs every planner `seeds` times on `query` under `profile`, prints the table and writes
/// `<out>/<planner>.svg` and `.png` of each planner's first run.
pub fn compare(
    title: &str,
    map: &PreparedMap,
    query: &Query,
    seeds: u64,
    profile: Profile,
    out: &Path,
) -> Result<(), Box<dyn Error>> {
    let predictor = cnrrt::load_predictor(None)?;
    std::fs::create_dir_all(out)?;
    println!(
        "{title}: {} x {} cells, margin {}, start ({}, {}), goal ({}, {})",
        map.raw().width(),
        map.raw().height(),
        map.margin(),
        query.start.x,
        query.start.y,
        query.goal.x,
        query.goal.y
    );
    println!(
        "{seeds} seeds per planner, the {profile} profile; model {}\n",
        predictor.name()
    );
    println!(
        "| planner | length (cells) | time (ms) | planning (ms) | inference (ms) | smoothness (rad) | success |"
    );
    println!("|---|---|---|---|---|---|---|");
    for kind in PLANNERS {
        let runs = if kind == PlannerKind::LtaStar {
            1
        } else {
            seeds
        };
        let mut solutions: Vec<Solution> = Vec::new();
        let mut first = None;
        for seed in 0..runs {
            let options = PlanOptions {
                record_tree: seed == 0, // the picture's tree; not timed differently enough to matter
                ..PlanOptions::with_profile(profile, seed)
            };
            let plan = map.plan(kind, query, Guidance::Model(&predictor), &options)?;
            solutions.push(plan.solution.clone());
            first.get_or_insert(plan);
        }
        let ok: Vec<&Solution> = solutions.iter().filter(|s| s.is_success()).collect();
        let lengths: Vec<f64> = ok.iter().map(|s| s.length).collect();
        let smooth: Vec<f64> = ok.iter().map(|s| s.smoothness).collect();
        let times: Vec<f64> = solutions
            .iter()
            .skip(1)
            .map(|s| s.elapsed.as_secs_f64() * 1e3)
            .collect();
        let times = if times.is_empty() {
            vec![solutions[0].elapsed.as_secs_f64() * 1e3]
        } else {
            times // the first run records the tree and warms caches; the others are timed
        };
        let timed = || solutions.iter().skip(usize::from(solutions.len() > 1));
        let inference: Vec<f64> = timed()
            .filter_map(|s| s.inference.map(|d| d.as_secs_f64() * 1e3))
            .collect();
        let planning: Vec<f64> = timed()
            .map(|s| (s.elapsed - s.inference.unwrap_or_default()).as_secs_f64() * 1e3)
            .collect();
        println!(
            "| {} | {} | {} | {} | {} | {} | {}/{} |",
            kind.name(),
            show(&lengths, 1),
            show(&times, 1),
            show(&planning, 2),
            show(&inference, 1),
            show(&smooth, 2),
            ok.len(),
            solutions.len()
        );
        // The picture of the first run, with the region the planner followed.
        let first = first.ok_or("no run")?;
        let svg = plan_picture(map, &first).to_svg();
        write_picture(&out.join(format!("{}.svg", kind.name())), &svg)?;
        write_picture(&out.join(format!("{}.png", kind.name())), &svg)?;
    }
    println!("\npictures: {}/<planner>.svg and .png", out.display());
    Ok(())
}

#[allow(dead_code)] // custom_map does not use it
/// Loads fixture scenario `map` (e.g. `hard/map1.png`) from `fixtures/maps`.
pub fn fixture(map: &str) -> Result<(PreparedMap, Query), Box<dyn Error>> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/maps");
    let scenarios: Vec<cnrrt::grid::generate::Scenario> =
        cnrrt::grid::scenarios::load_scenarios(dir.join("scenarios.json"))?;
    let s = scenarios
        .iter()
        .find(|s| s.map == map)
        .ok_or_else(|| format!("no scenario for {map} in fixtures/maps/scenarios.json"))?;
    let raw = cnrrt::grid::io::load_map(dir.join(&s.map))?;
    let start = cnrrt::core::Point::new(s.start[0], s.start[1]);
    let goal = cnrrt::core::Point::new(s.goal[0], s.goal[1]);
    Ok((PreparedMap::new(raw, s.margin)?, Query::new(start, goal)))
}

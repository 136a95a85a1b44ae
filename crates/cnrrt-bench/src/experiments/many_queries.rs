//! `cnrrt-bench many-queries`: many queries on one map, answered by one prepared map against
//! the one-shot path (the map inflated and its corners extracted again for every query), per
//! planner (many-queries.md).
use super::Failure;
use crate::reliability::median;
use crate::report::{provenance, save};
use cnrrt::Query;
use cnrrt::core::{Point, SeededRng, Solution};
use cnrrt::grid::generate::{GeneratorOptions, sample_pairs};
use cnrrt::grid::{OccupancyGrid, io};
use cnrrt::{Guidance, PlanOptions, PlannerKind, Predictor, Preparation, PreparedMap};
use std::fmt::Write as _;
use std::path::Path;
use std::time::{Duration, Instant};

/// A map and the queries asked on it.
struct Workload {
    name: String,
    raw: OccupancyGrid,
    margin: f64,
    queries: Vec<Query>,
    planners: Vec<PlannerKind>,
}

/// The seed of the hard map's drawn queries: fresh, used by no other set.
const QUERY_SEED: u64 = 4_200_001;

fn workloads(fixtures: &Path, queries: usize) -> Result<Vec<Workload>, Failure> {
    // A hard fixture map and `queries` start–goal pairs drawn from its largest free region.
    let map = fixtures.join("maps/hard/map1.png");
    let raw = io::load_map(&map)?;
    let margin = cnrrt::grid::DEFAULT_MARGIN;
    let planning = raw.inflate(margin)?;
    let mut rng = SeededRng::new(QUERY_SEED);
    let pairs = sample_pairs(&planning, queries, &GeneratorOptions::default(), &mut rng);
    let hard = Workload {
        name: "fixtures/maps/hard/map1.png".into(),
        raw,
        margin,
        queries: pairs.into_iter().map(|(s, g)| Query::new(s, g)).collect(),
        planners: PlannerKind::ALL.to_vec(),
    };
    // The 1024² street map and `queries` of its scenarios, spread evenly over the file.
    let name = "Berlin_0_1024.map";
    let scen = io::load_scen(fixtures.join(format!("movingai/{name}.scen")))?;
    let n = queries.min(scen.len());
    let centre = |(x, y): (usize, usize)| Point::new(x as f64, y as f64);
    let street = Workload {
        name: format!("fixtures/movingai/{name}"),
        raw: io::load_map(fixtures.join("movingai").join(name))?,
        margin: 0.0,
        queries: (0..n)
            .map(|i| &scen[i * scen.len() / n.max(1)])
            .map(|e| Query::new(centre(e.start), centre(e.goal)))
            .collect(),
        planners: vec![PlannerKind::LtaStar, PlannerKind::ConvexNeuralRrtStar],
    };
    Ok(vec![hard, street])
}

/// One planner's figures on one workload.
struct Row {
    planner: PlannerKind,
    one_shot: Vec<f64>,
    prepared: Vec<f64>,
    solved: usize,
    identical: usize,
    same_length: usize,
}

fn plan_once(
    map: &PreparedMap,
    kind: PlannerKind,
    query: &Query,
    predictor: &Predictor,
    seed: u64,
) -> Result<Solution, Failure> {
    let options = PlanOptions::practical(seed);
    Ok(map
        .plan(kind, query, Guidance::Model(predictor), &options)?
        .solution)
}

/// Runs every planner of every workload both ways and writes `many-queries.md`.
pub fn many_queries(
    fixtures: &Path,
    queries: usize,
    model: Option<&Path>,
    out: &Path,
) -> Result<(), Failure> {
    let predictor = cnrrt::load_predictor(model)?;
    let mut md = String::new();
    writeln!(md, "# Many queries on one prepared map\n")?;
    writeln!(
        md,
        "Regenerate: `cargo run --release -p cnrrt-bench -- many-queries --queries {queries}`.\n"
    )?;
    writeln!(md, "Machine: {}.  ", provenance())?;
    writeln!(
        md,
        "Each planner answers the same queries twice, one at a time, under the practical profile (the default) with the query's index as its seed and the shipped model ({}) loaded once:\n\n- **one-shot**: `PreparedMap::with_preparation(raw, margin, Preparation::Light)` for every query, then the plan: the map is inflated and its corners extracted again each time and LTA* runs its one-shot search, as every call did before the prepared map existed and as `cnrrt plan` does;\n- **prepared**: one `PreparedMap::new` (full preparation: LTA*'s corner visibility graph and landmark heuristic too) for all the queries, then the plans.\n\nTimes are wall-clock milliseconds per query, medians over the queries; the one-shot figure includes the preparation, the prepared one does not (it is reported once, above each table). A command-line call (`cnrrt plan`) also loads the model each time: {load:.1} ms for this model here, measured below; `cnrrt batch` loads it once. \"Same path\" counts the queries whose path is identical both ways, \"same length\" those whose length is (within 1e-9 cells: an exact planner may break a tie between equally short paths differently). The build is `--release`, whose overflow checks stay on for the workspace's crates (docs/decisions.md).\n",
        predictor.name(),
        load = model_load_ms(model)?
    )?;
    for w in workloads(fixtures, queries)? {
        let map = PreparedMap::new(w.raw.clone(), w.margin)?;
        writeln!(
            md,
            "## {} (margin {}), {} queries\n",
            w.name,
            w.margin,
            w.queries.len()
        )?;
        writeln!(
            md,
            "Preparation (inflation, corners, LTA*'s structures): {:.2} ms once, `PreparedMap::prepare_time`; {} corners.\n",
            ms(map.prepare_time()),
            map.corners().len()
        )?;
        writeln!(
            md,
            "| planner | solved | one-shot (ms/query) | prepared (ms/query) | saved per query (ms) | speed-up | one-shot total (s) | prepared total (s) | same path | same length |"
        )?;
        writeln!(md, "|---|---|---|---|---|---|---|---|---|---|")?;
        for &kind in &w.planners {
            let row = measure(&w, &map, kind, &predictor)?;
            eprintln!("{}: {kind} done", w.name);
            let (a, b) = (
                median(row.one_shot.clone()).unwrap_or(f64::NAN),
                median(row.prepared.clone()).unwrap_or(f64::NAN),
            );
            let total = |v: &[f64]| v.iter().sum::<f64>() / 1e3;
            writeln!(
                md,
                "| {} | {}/{} | {a:.3} | {b:.3} | {:.3} | {:.2}× | {:.2} | {:.2} | {}/{} | {}/{} |",
                row.planner,
                row.solved,
                w.queries.len(),
                a - b,
                a / b,
                total(&row.one_shot),
                total(&row.prepared),
                row.identical,
                w.queries.len(),
                row.same_length,
                w.queries.len()
            )?;
        }
        writeln!(md)?;
    }
    save(out, "many-queries.md", &md)?;
    println!("{md}");
    Ok(())
}

fn measure(
    w: &Workload,
    map: &PreparedMap,
    kind: PlannerKind,
    predictor: &Predictor,
) -> Result<Row, Failure> {
    let mut row = Row {
        planner: kind,
        one_shot: Vec::with_capacity(w.queries.len()),
        prepared: Vec::with_capacity(w.queries.len()),
        solved: 0,
        identical: 0,
        same_length: 0,
    };
    for (i, query) in w.queries.iter().enumerate() {
        let seed = i as u64;
        let started = Instant::now();
        // One query's preparation, as `cnrrt plan` does it: inflation and corners, no
        // quadratic LTA* step (LTA* then runs its one-shot search).
        let fresh = PreparedMap::with_preparation(w.raw.clone(), w.margin, Preparation::Light)?;
        let alone = plan_once(&fresh, kind, query, predictor, seed)?;
        row.one_shot.push(ms(started.elapsed()));
        let started = Instant::now();
        let shared = plan_once(map, kind, query, predictor, seed)?;
        row.prepared.push(ms(started.elapsed()));
        row.solved += usize::from(shared.is_success());
        row.identical += usize::from(alone.path == shared.path);
        // Exact planners may break a tie between equally short paths differently.
        let same = alone.length == shared.length || (alone.length - shared.length).abs() <= 1e-9;
        row.same_length += usize::from(same);
    }
    Ok(row)
}

/// The median time to load and optimise the model, over five loads.
fn model_load_ms(model: Option<&Path>) -> Result<f64, Failure> {
    let path = cnrrt::models::find_model(model)?;
    let mut loads = Vec::new();
    for _ in 0..5 {
        let started = Instant::now();
        Predictor::load(&path)?;
        loads.push(ms(started.elapsed()));
    }
    Ok(median(loads).unwrap_or(f64::NAN))
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

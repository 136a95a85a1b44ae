//! `cnrrt batch`: many queries on one map, prepared once, with the guidance loaded once.
use crate::Failure;
use crate::planning::{PlanArgs, Session, plan_json};
use cnrrt::Query;
use cnrrt::grid::io::load_scen;
use std::path::Path;
use std::time::Instant;

/// A query as a JSON file may write it: `{"start": [x, y], "goal": [x, y], ...}` (the
/// scenario files' objects, other keys ignored) or a pair `[[x, y], [x, y]]`.
#[derive(serde::Deserialize)]
#[serde(untagged)]
enum JsonQuery {
    Object { start: [f64; 2], goal: [f64; 2] },
    Pair([[f64; 2]; 2]),
}

/// The queries of `file`: a Moving AI `.scen` (start and goal are the centres of the cells
/// named; the map's size must be the one the file was made for) or a JSON array of queries.
pub fn load_queries(file: &Path, width: usize, height: usize) -> Result<Vec<Query>, Failure> {
    let is_scen = file
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("scen"));
    if is_scen {
        let entries = load_scen(file)?;
        if let Some(e) = entries
            .iter()
            .find(|e| (e.width, e.height) != (width, height))
        {
            return Err(Failure(format!(
                "{}: a scenario is for a {}x{} map but the map is {width}x{height}; expected the .scen of this map",
                file.display(),
                e.width,
                e.height
            )));
        }
        let centre = |(x, y): (usize, usize)| [x as f64, y as f64];
        return Ok(entries
            .iter()
            .map(|e| Query::from_xy(centre(e.start), centre(e.goal)))
            .collect());
    }
    let text = std::fs::read_to_string(file)
        .map_err(|e| Failure(format!("{}: cannot read: {e}", file.display())))?;
    let queries: Vec<JsonQuery> = serde_json::from_str(&text).map_err(|e| {
        Failure(format!(
            "{}: {e}; expected a .scen file or a JSON array of {{\"start\": [x, y], \"goal\": [x, y]}} objects or [[x, y], [x, y]] pairs",
            file.display()
        ))
    })?;
    Ok(queries
        .into_iter()
        .map(|q| match q {
            JsonQuery::Object { start, goal } | JsonQuery::Pair([start, goal]) => {
                Query::from_xy(start, goal)
            }
        })
        .collect())
}

/// Prepares the map and loads the guidance once, then prints one JSON line first (the map,
/// the planner, the number of queries, `prepare_s` and `model_load_s`) and one line per query
/// in the fields of `cnrrt plan --json` plus `"query"` (its index). A query that cannot be
/// planned (a start in an obstacle, say) gets `"success": false` and `"error"` instead of
/// ending the batch. With `threads > 1` the queries are shared out over threads that plan on
/// the same prepared map; the lines keep the queries' order and content.
pub fn run(args: &PlanArgs, scen: &Path, threads: usize) -> Result<Vec<String>, Failure> {
    if threads == 0 {
        return Err(Failure("--threads 0: expected at least 1".into()));
    }
    let started = Instant::now();
    let mut session = Session::prepare(args, cnrrt::Preparation::Full, false)?;
    let prepare_s = started.elapsed().as_secs_f64();
    let queries = load_queries(scen, session.map.raw().width(), session.map.raw().height())?;
    let loading = Instant::now();
    session.load_guidance()?;
    let model_load_s = (args.mask.is_none() && args.planner.region().is_some())
        .then(|| loading.elapsed().as_secs_f64());
    let line = |i: usize| {
        let q = &queries[i];
        let mut out = match session.plan(q) {
            Ok(plan) => plan_json(args, &args.map, &plan),
            Err(Failure(message)) => serde_json::json!({
                "planner": args.planner.name(),
                "start": [q.start.x, q.start.y],
                "goal": [q.goal.x, q.goal.y],
                "success": false,
                "error": message,
            }),
        };
        out["query"] = serde_json::json!(i);
        out.to_string()
    };
    let mut lines = vec![
        serde_json::json!({
            "map": args.map.display().to_string(),
            "planner": args.planner.name(),
            "profile": args.profile.name(),
            "queries": queries.len(),
            "threads": threads,
            "prepare_s": prepare_s,
            "model_load_s": model_load_s,
        })
        .to_string(),
    ];
    let mut planned: Vec<(usize, String)> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads)
            .map(|t| {
                let line = &line;
                let n = queries.len();
                scope.spawn(move || {
                    (t..n)
                        .step_by(threads)
                        .map(|i| (i, line(i)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        let mut all = Vec::with_capacity(queries.len());
        for worker in workers {
            all.extend(
                worker
                    .join()
                    .map_err(|_| Failure("a planning thread failed".into()))?,
            );
        }
        Ok::<_, Failure>(all)
    })?;
    planned.sort_by_key(|(i, _)| *i);
    lines.extend(planned.into_iter().map(|(_, l)| l));
    Ok(lines)
}

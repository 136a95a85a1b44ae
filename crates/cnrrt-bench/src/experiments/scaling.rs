//! `cnrrt-bench scaling`: time and length on the Moving AI city maps at 256, 512 and 1024
//! cells a side (scaling.md and scaling-time.svg/.png).
use super::Failure;
use crate::Posed;
use crate::plot::{COLORS, Series, line_chart};
use crate::report::{config_text, fmt_stat, heading, save};
use crate::{PAPER_PLANNERS, Stat};
use cnrrt::Query;
use cnrrt::grid::io;
use cnrrt::{Guidance, PlanOptions, PlannerKind, PreparedMap};
use std::fmt::Write as _;
use std::path::Path;

/// Runs the paper's five planners on `queries` long queries per map of `data`, `seeds` times
/// each, and writes the table and the chart into `out`.
pub fn scaling(
    data: &Path,
    queries: usize,
    seeds: u64,
    model: Option<&Path>,
    out: &Path,
) -> Result<(), Failure> {
    let predictor = cnrrt::load_predictor(model)?;
    let planners = PAPER_PLANNERS;
    let sizes = [256usize, 512, 1024];
    let mut md = heading(
        "Scaling to larger maps (Moving AI Berlin_0 at 256, 512, 1024)",
        &format!(
            "`cargo run --release -p cnrrt-bench -- scaling --queries {queries} --seeds {seeds}` (maps from `{}`)",
            data.display()
        ),
    );
    writeln!(
        md,
        "Margin 0 (the maps are already the planning grids), paper parameters ({}): the step and radius are in cells, so the larger maps need more of them and RRT* variants with a fixed budget fail more often. The 224×224 model sees each map downscaled by max(w, h)/224 (docs/decisions.md) and its prediction is brought back by nearest neighbour. {queries} queries per map from the longest .scen buckets, {seeds} seeds each (LTA* once). Each map is prepared once (inflation, corners, LTA*'s structures; not in the times); time is the query on the prepared map, inference included.\n",
        config_text(&PlannerKind::RrtStar.paper_config())
    )?;
    writeln!(
        md,
        "| size | planner | success | length (cells) | length / LTA* | time (ms) | planning (ms) | inference (ms) |"
    )?;
    writeln!(md, "|---|---|---|---|---|---|---|---|")?;
    let mut time_series: Vec<Vec<(f64, f64)>> = vec![Vec::new(); planners.len()];
    for size in sizes {
        let name = format!("Berlin_0_{size}.map");
        let raw = io::load_map(data.join(&name))?;
        let scen = io::load_scen(data.join(format!("{name}.scen")))?;
        // The longest queries: evenly spread over the last fifth of the file (highest buckets).
        let tail = &scen[scen.len() * 4 / 5..];
        let picks: Vec<_> = (0..queries.min(tail.len()))
            .map(|i| &tail[i * tail.len() / queries.min(tail.len())])
            .collect();
        // One prepared map answers every query on it.
        let map = std::sync::Arc::new(PreparedMap::new(raw, 0.0)?);
        let mut qs = Vec::new();
        for e in picks {
            let start = cnrrt::core::Point::new(e.start.0 as f64, e.start.1 as f64);
            let goal = cnrrt::core::Point::new(e.goal.0 as f64, e.goal.1 as f64);
            if let Ok(q) = Posed::new(map.clone(), Query::new(start, goal), &name) {
                qs.push(q);
            }
        }
        let optimum: Vec<f64> = qs
            .iter()
            .map(|q| {
                let exact = q.plan(PlannerKind::LtaStar, Guidance::None, &PlanOptions::paper(0));
                exact.map(|plan| plan.solution.length)
            })
            .collect::<Result<_, _>>()?;
        for (k, &kind) in planners.iter().enumerate() {
            let mut runs = Vec::new();
            for (qi, q) in qs.iter().enumerate() {
                let n = if kind == PlannerKind::LtaStar {
                    1
                } else {
                    seeds
                };
                for seed in 0..n {
                    let options = PlanOptions::paper(seed);
                    let s = q
                        .plan(kind, Guidance::Model(&predictor), &options)?
                        .solution;
                    runs.push((qi, s));
                }
            }
            let ok: Vec<_> = runs.iter().filter(|(_, s)| s.is_success()).collect();
            let length = Stat::of(ok.iter().map(|(_, s)| s.length));
            let ratio = Stat::of(ok.iter().map(|(qi, s)| s.length / optimum[*qi]));
            let time = Stat::of(runs.iter().map(|(_, s)| s.elapsed.as_secs_f64()));
            let inference = Stat::of(
                runs.iter()
                    .filter_map(|(_, s)| s.inference.map(|d| d.as_secs_f64())),
            );
            let planning = Stat::of(
                runs.iter()
                    .map(|(_, s)| (s.elapsed - s.inference.unwrap_or_default()).as_secs_f64()),
            );
            writeln!(
                md,
                "| {size} | {} | {:.0}% | {} | {} | {} | {} | {} |",
                kind.name(),
                100.0 * ok.len() as f64 / runs.len().max(1) as f64,
                fmt_stat(length, 1.0, 1),
                fmt_stat(ratio, 1.0, 3),
                fmt_stat(time, 1e3, 1),
                fmt_stat(planning, 1e3, 2),
                fmt_stat(inference, 1e3, 1)
            )?;
            if let Some(t) = time {
                time_series[k].push((size as f64, t.mean * 1e3));
            }
        }
    }
    let series: Vec<Series> = planners
        .iter()
        .enumerate()
        .map(|(k, kind)| Series {
            label: kind.name().into(),
            points: time_series[k].clone(),
            color: COLORS[k],
            dashed: false,
        })
        .collect();
    let svg = line_chart(
        "Time per query against map size",
        "cells per side",
        "mean time (ms)",
        &series,
    );
    save(out, "scaling-time.svg", &svg)?;
    cnrrt::picture::write_picture(&out.join("scaling-time.png"), &svg)?;
    writeln!(md, "\n![time against size](scaling-time.png)")?;
    save(out, "scaling.md", &md)?;
    print!("{md}");
    Ok(())
}

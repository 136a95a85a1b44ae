//! `cnrrt-bench paper`: the paper's Tables 1–3 on the fixture maps, per difficulty and per
//! map (paper-tables.md, .csv and .json).
use super::Failure;
use crate::report::{config_text, fmt_stat, guided_text, heading, provenance, save};
use crate::{DENSITIES, Protocol, Run, Stat, density_name, fixture_problems, run};
use cnrrt::PlannerKind;
use std::fmt::Write as _;
use std::path::Path;

/// Runs the paper's five planners (and Neural Informed RRT* without Neural Connect) `seeds`
/// times per map and writes the tables into `out`.
pub fn paper(seeds: u64, model: Option<&Path>, out: &Path) -> Result<(), Failure> {
    let problems = fixture_problems(crate::fixtures_dir())?;
    let predictor = cnrrt::load_predictor(model)?;
    let protocol = Protocol {
        seeds,
        both_neural_connect: true,
        ..Protocol::default()
    };
    let total = problems.len() * (5 * seeds as usize + 1);
    // Table rows: every planner, and Neural Informed RRT* without Neural Connect after it.
    let rows: Vec<(PlannerKind, &str)> = protocol
        .planners
        .iter()
        .flat_map(|&k| {
            let extra =
                (k == PlannerKind::NeuralInformedRrtStar).then_some((k, crate::NO_NEURAL_CONNECT));
            std::iter::once((k, "")).chain(extra)
        })
        .collect();
    let bar = cnrrt_dataset::progress_bar(total, "runs");
    let runs = run(&problems, &protocol, Some(&predictor), |d| {
        bar.set_position(d as u64)
    })?;
    bar.finish_and_clear();

    let mut md = heading(
        "The paper's protocol on the fixture maps (Tables 1–3)",
        &format!(
            "`cargo run --release -p cnrrt-bench -- paper --seeds {seeds}` (writes paper-tables.md, .csv and .json here)"
        ),
    );
    writeln!(
        md,
        "Parameters: RRT*, Neural and Neural Informed RRT*: {}; Convex-Neural RRT*: {}; {}; margin 2; {seeds} seeds; LTA* once (deterministic). Time is the whole query; planning is time without the inference, inference the model's part (the paper's times exclude inference: compare its times with the planning column). Mean ± std; length and smoothness over successful runs.\n",
        config_text(&PlannerKind::RrtStar.paper_config()),
        config_text(&PlannerKind::ConvexNeuralRrtStar.paper_config()),
        guided_text(&protocol.guided),
    )?;
    let mut csv = String::from(
        "scope,planner,runs,success_rate,length_mean,length_std,time_s_mean,time_s_std,smoothness_mean,smoothness_std,planning_s_mean,planning_s_std,inference_s_mean,inference_s_std\n",
    );
    let mut add = |md: &mut String, scope: &str, keep: &dyn Fn(&Run) -> bool| -> std::fmt::Result {
        writeln!(
            md,
            "| planner | length (cells) | time (ms) | planning (ms) | inference (ms) | smoothness (rad) | success |"
        )?;
        writeln!(md, "|---|---|---|---|---|---|---|")?;
        for &(kind, variant) in &rows {
            let s = crate::summarise_variant(&runs, kind, variant, keep);
            writeln!(
                md,
                "| {} | {} | {} | {} | {} | {} | {:.0}% |",
                s.planner,
                fmt_stat(s.length, 1.0, 1),
                fmt_stat(s.time_s, 1e3, 2),
                fmt_stat(s.planning_s, 1e3, 2),
                fmt_stat(s.inference_s, 1e3, 2),
                fmt_stat(s.smoothness, 1.0, 2),
                100.0 * s.success_rate
            )?;
            let f = |v: Option<Stat>| {
                v.map_or((String::new(), String::new()), |v| {
                    (v.mean.to_string(), v.std.to_string())
                })
            };
            let (lm, ls) = f(s.length);
            let (tm, ts) = f(s.time_s);
            let (sm, ss) = f(s.smoothness);
            let (pm, ps) = f(s.planning_s);
            let (im, is) = f(s.inference_s);
            writeln!(
                csv,
                "{scope},{},{},{},{lm},{ls},{tm},{ts},{sm},{ss},{pm},{ps},{im},{is}",
                s.planner, s.runs, s.success_rate
            )?;
        }
        writeln!(md)
    };
    writeln!(md, "## By difficulty\n")?;
    for d in DENSITIES {
        writeln!(md, "### {}\n", density_name(d))?;
        add(&mut md, density_name(d), &|r: &Run| r.density == d)?;
    }
    writeln!(md, "## By map\n")?;
    for p in &problems {
        writeln!(md, "### {}\n", p.name)?;
        add(&mut md, &p.name, &|r: &Run| r.map == p.name)?;
    }
    save(out, "paper-tables.md", &md)?;
    save(out, "paper-tables.csv", &csv)?;
    let json = serde_json::json!({ "provenance": provenance(), "seeds": seeds, "model": predictor.name(), "runs": runs });
    save(
        out,
        "paper-tables.json",
        serde_json::to_string_pretty(&json)?,
    )?;
    print!("{md}");
    Ok(())
}

//! `cnrrt-bench quality`: the learned planners on the fixture problems against the LTA*
//! optimum (neural-quality.md and .json).
use super::Failure;
use crate::report::{config_text, fmt_stat, guided_text, provenance, save};
use crate::{
    DENSITIES, Protocol, Run, SAMPLING_PLANNERS, Stat, density_name, fixture_problems, run,
    summarise,
};
use cnrrt::PlannerKind;
use cnrrt::core::RrtStarConfig;
use std::fmt::Write as _;
use std::path::Path;

/// Runs the experiment: `seeds` runs per learned planner and map with the paper's parameters
/// and these overrides, and writes the tables into `out`.
pub fn quality(
    seeds: u64,
    model: Option<&Path>,
    out: &Path,
    corner_radius: f64,
    shortcut: bool,
    sampler: cnrrt::SamplerOptions,
) -> Result<(), Failure> {
    let problems = fixture_problems(crate::fixtures_dir())?;
    let predictor = cnrrt::load_predictor(model)?;
    let protocol = Protocol {
        seeds,
        guided: cnrrt::PlanOptions {
            corner_radius,
            sampler: Some(sampler),
            ..cnrrt::PlanOptions::paper(0)
        },
        shortcut,
        ..Protocol::default()
    };
    let total = problems.len() * (4 * seeds as usize + 1);
    let bar = cnrrt_dataset::progress_bar(total, "runs");
    let runs = run(&problems, &protocol, Some(&predictor), |d| {
        bar.set_position(d as u64)
    })?;
    bar.finish_and_clear();

    let optimum = |map: &str| {
        runs.iter()
            .find(|r| r.map == map && r.planner == PlannerKind::LtaStar)
            .and_then(|r| r.length)
    };
    // Length relative to the LTA* optimum, per successful run.
    let excess = |r: &Run| Some(r.length? / optimum(&r.map)? - 1.0);
    let learned = SAMPLING_PLANNERS;

    let mut md = String::new();
    writeln!(
        md,
        "# Learned planners against the LTA* optimum (fixture maps)\n"
    )?;
    let flags = format!(
        "--seeds {seeds} --corner-radius {corner_radius} --alpha-pred {} --alpha-explore {}{}{}",
        sampler.alpha_pred,
        sampler.alpha_explore,
        if shortcut { " --shortcut" } else { "" },
        sampler.rescue_after.map_or(String::new(), |a| format!(
            " --rescue-after {a} --rescue-share {}{}",
            sampler.rescue_share,
            match sampler.rescue_region {
                cnrrt::RescueRegion::Uniform => "",
                cnrrt::RescueRegion::PathRegion => " --rescue-region path-region",
            }
        ))
    );
    writeln!(
        md,
        "Regenerate: `cargo run --release -p cnrrt-bench -- quality {flags}` (writes this file and neural-quality.json).\n"
    )?;
    writeln!(
        md,
        "Convex-Neural RRT* corner radius around the predicted region: {corner_radius} cells; shortcutting: {}.\n",
        if shortcut {
            "on (all RRT* variants)"
        } else {
            "off (as the paper)"
        }
    )?;
    writeln!(md, "Machine: {}.  ", provenance())?;
    writeln!(
        md,
        "Model: `{}` ({:.0} ms to load). Parameters: RRT*, Neural and Neural Informed RRT*: {}; Convex-Neural RRT*: {}; {}; margin 2; {seeds} seeds per planner and map; LTA* once (deterministic).\n",
        predictor.name(),
        predictor.load_time().as_secs_f64() * 1e3,
        config_text(&RrtStarConfig {
            shortcut,
            ..PlannerKind::RrtStar.paper_config()
        }),
        config_text(&RrtStarConfig {
            shortcut,
            ..PlannerKind::ConvexNeuralRrtStar.paper_config()
        }),
        guided_text(&protocol.guided),
    )?;
    writeln!(md, "## By difficulty\n")?;
    writeln!(
        md,
        "Excess = path length / LTA* length − 1, over successful runs (mean ± std). Time is the whole query; planning is the time without the inference.\n"
    )?;
    writeln!(
        md,
        "| difficulty | planner | runs | success | length (cells) | excess over LTA* | smoothness (rad) | time (ms) | planning (ms) | inference (ms) |"
    )?;
    writeln!(md, "|---|---|---|---|---|---|---|---|---|---|")?;
    let mut json_rows = Vec::new();
    for d in DENSITIES {
        for kind in learned.iter().copied().chain([PlannerKind::LtaStar]) {
            let s = summarise(&runs, kind, |r| r.density == d);
            let ex = Stat::of(
                runs.iter()
                    .filter(|r| r.planner == kind && r.density == d)
                    .filter_map(excess),
            );
            writeln!(
                md,
                "| {} | {} | {} | {:.1}% | {} | {} | {} | {} | {} | {} |",
                density_name(d),
                kind.name(),
                s.runs,
                100.0 * s.success_rate,
                s.length.map_or("–".into(), |v| v.show(1)),
                ex.map_or("–".into(), |v| format!(
                    "{:+.2}% ± {:.2}%",
                    100.0 * v.mean,
                    100.0 * v.std
                )),
                s.smoothness.map_or("–".into(), |v| v.show(2)),
                fmt_stat(s.time_s, 1e3, 1),
                fmt_stat(s.planning_s, 1e3, 2),
                fmt_stat(s.inference_s, 1e3, 1),
            )?;
            json_rows.push(serde_json::json!({
                "difficulty": density_name(d), "summary": s, "excess": ex,
            }));
        }
    }
    writeln!(md, "\n## By map (Convex-Neural RRT*)\n")?;
    writeln!(
        md,
        "| map | LTA* length | success | length | excess | time (ms) | planning (ms) | inference (ms) |"
    )?;
    writeln!(md, "|---|---|---|---|---|---|---|---|")?;
    for p in &problems {
        let k = PlannerKind::ConvexNeuralRrtStar;
        let s = summarise(&runs, k, |r| r.map == p.name);
        let ex = Stat::of(
            runs.iter()
                .filter(|r| r.planner == k && r.map == p.name)
                .filter_map(excess),
        );
        let inf = Stat::of(
            runs.iter()
                .filter(|r| r.planner == k && r.map == p.name)
                .filter_map(|r| r.inference_s),
        );
        writeln!(
            md,
            "| {} | {} | {:.0}% | {} | {} | {} | {} | {} |",
            p.name,
            optimum(&p.name).map_or("–".into(), |v| format!("{v:.1}")),
            100.0 * s.success_rate,
            s.length.map_or("–".into(), |v| v.show(1)),
            ex.map_or("–".into(), |v| format!("{:+.2}%", 100.0 * v.mean)),
            s.time_s
                .map_or("–".into(), |v| format!("{:.1}", 1e3 * v.mean)),
            s.planning_s
                .map_or("–".into(), |v| format!("{:.2}", 1e3 * v.mean)),
            inf.map_or("–".into(), |v| format!("{:.1}", 1e3 * v.mean)),
        )?;
    }
    save(out, "neural-quality.md", &md)?;
    let json = serde_json::json!({
        "provenance": provenance(),
        "model": predictor.name(),
        "seeds": seeds,
        "by_difficulty": json_rows,
        "runs": runs,
    });
    save(
        out,
        "neural-quality.json",
        serde_json::to_string_pretty(&json)?,
    )?;
    print!("{md}");
    Ok(())
}

//! `cnrrt-bench noise`: Convex-Neural RRT* with shifted or deleted predicted corners, as the
//! change from the clean prediction (noise.md and .json; paper §4.5).
use super::Failure;
use crate::report::{fmt_stat, heading, provenance, save};
use crate::{Protocol, Run, Stat, density_name, fixture_problems, run, summarise};
use cnrrt::{Noise, PlannerKind};
use std::fmt::Write as _;
use std::path::Path;

/// Runs Convex-Neural RRT* under `profile` `seeds` times per fixture map and noise setting
/// and writes the tables into `out`.
pub fn noise(
    seeds: u64,
    profile: cnrrt::Profile,
    model: Option<&Path>,
    out: &Path,
) -> Result<(), Failure> {
    let problems = fixture_problems(crate::fixtures_dir())?;
    let predictor = cnrrt::load_predictor(model)?;
    let settings = [
        ("clean", Noise::None),
        ("shift σ = 2", Noise::Shift { sigma: 2.0 }),
        ("shift σ = 4", Noise::Shift { sigma: 4.0 }),
        ("delete 30%", Noise::Delete { fraction: 0.3 }),
        ("delete 60%", Noise::Delete { fraction: 0.6 }),
    ];
    let bar = cnrrt_dataset::progress_bar(problems.len() * settings.len() * seeds as usize, "runs");
    let mut all: Vec<(usize, Run)> = Vec::new();
    for (i, (_, n)) in settings.iter().enumerate() {
        let protocol = Protocol {
            planners: vec![PlannerKind::ConvexNeuralRrtStar],
            seeds,
            guided: cnrrt::PlanOptions {
                noise: *n,
                ..cnrrt::PlanOptions::paper(0)
            },
            profile,
            ..Protocol::default()
        };
        let base = all.len();
        let runs = run(&problems, &protocol, Some(&predictor), |d| {
            bar.set_position((base + d) as u64)
        })?;
        all.extend(runs.into_iter().map(|r| (i, r)));
    }
    bar.finish_and_clear();
    let flags = if profile == cnrrt::Profile::Paper {
        String::new()
    } else {
        format!(" --profile {profile} --out {}", out.display())
    };
    let mut md = heading(
        "Robustness to prediction noise (paper §4.5)",
        &format!(
            "`cargo run --release -p cnrrt-bench -- noise --seeds {seeds}{flags}`. Profile: {profile}"
        ),
    );
    writeln!(
        md,
        "Convex-Neural RRT* on the 18 fixture maps, {seeds} seeds per setting and map, the {profile} profile. The predicted corners are shifted by N(0, σ²) per axis (rounded to cells) or deleted independently, before the hull is formed. Change = relative to the clean prediction's mean; time includes inference.\n"
    )?;
    let mut json = Vec::new();
    for scope in ["all", "sparse", "medium", "hard"] {
        writeln!(md, "## {scope}\n")?;
        writeln!(
            md,
            "| setting | length (cells) | Δ length | time (ms) | Δ time | planning (ms) | inference (ms) | smoothness (rad) | Δ smoothness | success | Δ success (points) |"
        )?;
        writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|")?;
        let sel = |i: usize| -> Vec<Run> {
            all.iter()
                .filter(|(j, r)| *j == i && (scope == "all" || density_name(r.density) == scope))
                .map(|(_, r)| r.clone())
                .collect()
        };
        let clean = summarise(&sel(0), PlannerKind::ConvexNeuralRrtStar, |_| true);
        for (i, (name, _)) in settings.iter().enumerate() {
            let s = summarise(&sel(i), PlannerKind::ConvexNeuralRrtStar, |_| true);
            let pct = |a: Option<Stat>, b: Option<Stat>| match (a, b) {
                (Some(a), Some(b)) if b.mean != 0.0 => {
                    format!("{:+.1}%", 100.0 * (a.mean / b.mean - 1.0))
                }
                _ => "–".into(),
            };
            writeln!(
                md,
                "| {name} | {} | {} | {} | {} | {} | {} | {} | {} | {:.1}% | {:+.1} |",
                fmt_stat(s.length, 1.0, 1),
                pct(s.length, clean.length),
                fmt_stat(s.time_s, 1e3, 2),
                pct(s.time_s, clean.time_s),
                fmt_stat(s.planning_s, 1e3, 2),
                fmt_stat(s.inference_s, 1e3, 1),
                fmt_stat(s.smoothness, 1.0, 2),
                pct(s.smoothness, clean.smoothness),
                100.0 * s.success_rate,
                100.0 * (s.success_rate - clean.success_rate)
            )?;
            json.push(serde_json::json!({ "scope": scope, "setting": name, "summary": s }));
        }
        writeln!(md)?;
    }
    save(out, "noise.md", &md)?;
    let json = serde_json::json!({ "provenance": provenance(), "seeds": seeds, "rows": json });
    save(out, "noise.json", serde_json::to_string_pretty(&json)?)?;
    print!("{md}");
    Ok(())
}

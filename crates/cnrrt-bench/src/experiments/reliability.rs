//! `cnrrt-bench reliability`: runs [`crate::reliability`] and writes practical.md (and the
//! ablation table) with the command, the machine and every practical number used.
use super::Failure;
use crate::reliability::{
    Collection, MaskSource, ReliabilityRun, Variant, collection_problems, median, run_reliability,
};
use crate::report::{config_text, fmt_value, guided_text, heading, provenance, save};
use cnrrt::{PlannerKind, PracticalSettings, Profile};
use std::fmt::Write as _;
use std::path::PathBuf;

/// The command line of `cnrrt-bench reliability`.
#[derive(Clone, Debug, clap::Args)]
pub struct ReliabilityArgs {
    /// `eval` (the committed sets: the figures to report) or `tune` (generated from seeds of
    /// their own: for choosing settings).
    #[arg(long, default_value = "eval")]
    pub collection: Collection,
    /// Seeds per variant and problem.
    #[arg(long, default_value_t = 10)]
    pub seeds: u64,
    /// Maps per generated set (tune only; eval uses the committed files).
    #[arg(long, default_value_t = 20)]
    pub maps: usize,
    /// Queries per Moving AI map size.
    #[arg(long, default_value_t = 10)]
    pub movingai_queries: usize,
    /// Only sets whose name contains this (e.g. `movingai`, `fixtures`, `maze`).
    #[arg(long)]
    pub only: Option<String>,
    /// Planners (comma-separated names).
    #[arg(
        long,
        default_value = "rrt-star,neural-rrt-star,neural-informed-rrt-star,convex-neural-rrt-star",
        value_delimiter = ','
    )]
    pub planners: Vec<PlannerKind>,
    /// Profiles (comma-separated: paper, practical).
    #[arg(long, default_value = "paper,practical", value_delimiter = ',')]
    pub profiles: Vec<Profile>,
    /// Also run Convex-Neural RRT*'s practical profile with each ingredient switched.
    #[arg(long)]
    pub ablate: bool,
    /// Practical numbers to change, `name=value` (names of `cnrrt::PracticalSettings`), for
    /// tuning.
    #[arg(long = "practical", value_delimiter = ',')]
    pub practical: Vec<String>,
    /// Where the learned planners' regions come from: `model` (the prediction) or `label`
    /// (the training label made from the LTA* answer: the oracle ablation).
    #[arg(long, default_value = "model")]
    pub mask_source: MaskSource,
    /// Guidance model (default: the facade's lookup).
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "docs/results")]
    pub out: PathBuf,
}

/// Applies `name=value` to `settings`.
pub fn apply_setting(settings: &mut PracticalSettings, assignment: &str) -> Result<(), String> {
    let (name, value) = assignment
        .split_once('=')
        .ok_or_else(|| format!("expected name=value, got {assignment:?}"))?;
    let num = || {
        value
            .parse::<f64>()
            .map_err(|_| format!("{name}: expected a number, got {value:?}"))
    };
    let flag = || {
        value
            .parse::<bool>()
            .map_err(|_| format!("{name}: expected true or false, got {value:?}"))
    };
    match name {
        "step_per_diagonal" => settings.step_per_diagonal = num()?,
        "radius_per_step" => settings.radius_per_step = num()?,
        "shrink_factor" => {
            settings.shrink_factor = match value {
                "none" => None,
                _ => Some(num()?),
            }
        }
        "iterations_per_reference" => settings.iterations_per_reference = num()?,
        "route_weight" => settings.route_weight = num()?,
        "plateau_window" => settings.plateau_window = num()? as usize,
        "plateau_relative" => settings.plateau_relative = num()?,
        "uniform_share" => settings.uniform_share = num()?,
        "corner_jitter" => settings.corner_jitter = num()?,
        "extend_to_reachable" => settings.extend_to_reachable = flag()?,
        "shortcut" => settings.shortcut = flag()?,
        "tighten" => settings.tighten = flag()?,
        "rescue_after" => {
            settings.rescue_after =
                match value {
                    "none" => None,
                    v => Some(v.parse().map_err(|_| {
                        format!("rescue_after: expected a count or none, got {v:?}")
                    })?),
                }
        }
        _ => return Err(format!("unknown practical setting {name:?}")),
    }
    Ok(())
}

/// The switches of the ablation: a name and the settings with that one ingredient changed.
fn switches(s: &PracticalSettings) -> Vec<(&'static str, PracticalSettings)> {
    vec![
        (
            "no uniform share",
            PracticalSettings {
                uniform_share: 0.0,
                ..*s
            },
        ),
        (
            "no corner jitter",
            PracticalSettings {
                corner_jitter: 0.0,
                ..*s
            },
        ),
        (
            "no path-region rescue",
            PracticalSettings {
                rescue_after: None,
                ..*s
            },
        ),
        (
            "with reachable extension",
            PracticalSettings {
                extend_to_reachable: true,
                ..*s
            },
        ),
        (
            "no shortcut or tightening",
            PracticalSettings {
                shortcut: false,
                tighten: false,
                ..*s
            },
        ),
        (
            "no tightening",
            PracticalSettings {
                tighten: false,
                ..*s
            },
        ),
        (
            "budget by distance alone",
            PracticalSettings {
                route_weight: 0.0,
                ..*s
            },
        ),
        (
            "the earlier budget (8000 by distance)",
            PracticalSettings {
                route_weight: 0.0,
                iterations_per_reference: 8000.0,
                ..*s
            },
        ),
        (
            "fixed r_near",
            PracticalSettings {
                shrink_factor: None,
                ..*s
            },
        ),
    ]
}

/// The practical profile with one ingredient switched at a time, then the paper's budgets
/// alone, then the same switches under the paper's budgets (where the budget no longer hides
/// them): `(row name, settings)`.
pub fn ablations(base: &PracticalSettings) -> Vec<(String, PracticalSettings)> {
    let paper_budget = PracticalSettings {
        step_per_diagonal: 0.0,     // the step's floor, the paper's 5
        radius_per_step: 7.0 / 5.0, // the paper's r_near = 7
        shrink_factor: None,
        iterations_per_reference: 1000.0,
        route_weight: 0.0,
        plateau_window: 100,
        plateau_relative: 0.01,
        ..*base
    };
    let mut rows: Vec<(String, PracticalSettings)> = switches(base)
        .into_iter()
        .map(|(n, s)| (n.to_string(), s))
        .collect();
    rows.push(("paper budgets (η 5, r 7, 1000 it.)".into(), paper_budget));
    for (name, s) in switches(&paper_budget).into_iter().take(4) {
        rows.push((format!("paper budgets, {name}"), s));
    }
    rows
}

fn settings_text(s: &PracticalSettings) -> String {
    format!(
        "step = max(5, {} × map diagonal), r_near = {} × step{}, iterations = ⌈{} × max(1, max(distance, {} × free-cell steps, diagonal/2) / {:.1})⌉, early stop when the cost improves by less than {} × distance over {} iterations, uniform share {}, corner jitter {} cells, reachable extension {}, shortcut {}, tightening {}, path-region rescue after {}",
        s.step_per_diagonal,
        s.radius_per_step,
        s.shrink_factor.map_or(String::new(), |f| format!(
            " shrinking as γ·√(ln n / n) with γ = {f} × 2·√1.5·√(area/π)"
        )),
        s.iterations_per_reference,
        s.route_weight,
        cnrrt::REFERENCE_DIAGONAL,
        s.plateau_relative,
        s.plateau_window,
        s.uniform_share,
        s.corner_jitter,
        on_off(s.extend_to_reachable),
        on_off(s.shortcut),
        on_off(s.tighten),
        s.rescue_after.map_or("never".to_string(), |a| format!(
            "{a} iterations without a path"
        )),
    )
}

fn on_off(b: bool) -> &'static str {
    if b { "on" } else { "off" }
}

/// One row's figures.
struct Row {
    runs: usize,
    success: f64,
    invalid: usize,
    ratio: Option<f64>,
    worst: Option<f64>,
    smoothness: Option<f64>,
    time_ms: Option<f64>,
    planning_ms: Option<f64>,
    inference_ms: Option<f64>,
}

fn row(runs: &[&ReliabilityRun]) -> Row {
    let ok: Vec<&&ReliabilityRun> = runs.iter().filter(|r| r.success).collect();
    let mean = |v: Vec<f64>| cnrrt::core::mean_std(&v).map(|(mean, _)| mean);
    let ratios: Vec<f64> = ok.iter().filter_map(|r| r.ratio).collect();
    Row {
        runs: runs.len(),
        success: if runs.is_empty() {
            0.0
        } else {
            ok.len() as f64 / runs.len() as f64
        },
        invalid: runs.iter().filter(|r| !r.valid).count(),
        worst: ratios.iter().copied().reduce(f64::max),
        ratio: mean(ratios),
        smoothness: mean(ok.iter().filter_map(|r| r.smoothness).collect()),
        time_ms: median(runs.iter().map(|r| 1e3 * r.time_s).collect()),
        planning_ms: median(
            runs.iter()
                .map(|r| 1e3 * (r.time_s - r.inference_s.unwrap_or(0.0)))
                .collect(),
        ),
        inference_ms: median(
            runs.iter()
                .filter_map(|r| r.inference_s)
                .map(|s| 1e3 * s)
                .collect(),
        ),
    }
}

fn table_row(md: &mut String, label: &str, r: &Row) -> std::fmt::Result {
    writeln!(
        md,
        "| {label} | {} | {:.1}% | {} | {} | {} | {} | {} | {} | {} |",
        r.runs,
        100.0 * r.success,
        r.invalid,
        fmt_value(r.ratio, 4),
        fmt_value(r.worst, 3),
        fmt_value(r.smoothness, 2),
        fmt_value(r.time_ms, 2),
        fmt_value(r.planning_ms, 2),
        fmt_value(r.inference_ms, 1),
    )
}

const HEADER: &str = "| variant | runs | success | invalid paths | length / LTA* (mean) | worst | smoothness (rad) | time (ms, median) | planning (ms, median) | inference (ms, median) |\n|---|---|---|---|---|---|---|---|---|---|";

/// Runs the experiment and writes the tables.
pub fn reliability(args: ReliabilityArgs) -> Result<(), Failure> {
    let collection = args.collection;
    let mut settings = PracticalSettings::default();
    for a in &args.practical {
        apply_setting(&mut settings, a)?;
    }
    let mut problems = collection_problems(collection, args.maps, args.movingai_queries)?;
    if let Some(only) = &args.only {
        problems.retain(|p| p.set.contains(only.as_str()));
    }
    let predictor = cnrrt::load_predictor(args.model.as_deref())?;
    let mut variants = Vec::new();
    for &kind in &args.planners {
        for &profile in &args.profiles {
            variants.push(Variant {
                settings,
                ..Variant::new(kind, profile)
            });
        }
    }
    if args.ablate {
        for (name, s) in ablations(&settings) {
            variants.push(Variant {
                kind: PlannerKind::ConvexNeuralRrtStar,
                profile: Profile::Practical,
                settings: s,
                label: format!("convex-neural-rrt-star (practical, {name})"),
            });
        }
    }
    let bar = cnrrt_dataset::progress_bar(
        problems.len() * variants.len() * args.seeds as usize,
        "runs",
    );
    let crate::reliability::ReliabilityResult {
        runs,
        optimum,
        coverage,
    } = run_reliability(
        &problems,
        &variants,
        args.seeds,
        &predictor,
        args.mask_source,
        |d| bar.set_position(d as u64),
    )?;
    bar.finish_and_clear();

    let mut sets: Vec<String> = Vec::new();
    for p in &problems {
        if !sets.contains(&p.set) {
            sets.push(p.set.clone());
        }
    }
    let mut command = format!(
        "cargo run --release -p cnrrt-bench -- reliability --collection {} --seeds {} --movingai-queries {}",
        args.collection, args.seeds, args.movingai_queries
    );
    if collection == Collection::Tune {
        write!(command, " --maps {}", args.maps)?;
    }
    if let Some(only) = &args.only {
        write!(command, " --only {only}")?;
    }
    let names: Vec<&str> = args.planners.iter().map(|k| k.name()).collect();
    write!(command, " --planners {}", names.join(","))?;
    let profiles: Vec<&str> = args.profiles.iter().map(|p| p.name()).collect();
    write!(command, " --profiles {}", profiles.join(","))?;
    if args.ablate {
        command.push_str(" --ablate");
    }
    if args.mask_source == MaskSource::Label {
        command.push_str(" --mask-source label");
    }
    if !args.practical.is_empty() {
        write!(command, " --practical {}", args.practical.join(","))?;
    }
    let source = match args.mask_source {
        MaskSource::Model => "the model's prediction",
        MaskSource::Label => "the LTA* label as the mask (the oracle ablation)",
    };
    let mut md = heading(
        &format!(
            "Both profiles against the LTA* optimum ({} collection, {source})",
            args.collection
        ),
        &format!("`{command}`"),
    );
    writeln!(
        md,
        "Model: `{}`. {} problems, {} seeds per variant (LTA* three times, its median time). The practical profile's numbers: {}. The paper profile: RRT*, Neural and Neural Informed RRT*: {}; Convex-Neural RRT*: {}; {}; no post-processing.\n",
        predictor.name(),
        problems.len(),
        args.seeds,
        settings_text(&settings),
        config_text(&PlannerKind::RrtStar.paper_config()),
        config_text(&PlannerKind::ConvexNeuralRrtStar.paper_config()),
        guided_text(&cnrrt::PlanOptions::paper(0)),
    )?;
    writeln!(
        md,
        "Every successful path is re-checked by the brute-force validity reference (`invalid paths` must be 0). Length / LTA* is over successful runs; LTA* is the exact optimum over convex corners, so a tightened path may be a little shorter (ratio below 1). Time is the query on its prepared map (inflation, corners and LTA*'s structures are prepared once per map, not timed), inference included; {}\n",
        match args.mask_source {
            MaskSource::Model =>
                "the model predicts once per problem and that measured time is added to each run.",
            MaskSource::Label =>
                "the label is made from the LTA* answer outside the timed query (inference 0), so the times are planning only.",
        }
    )?;
    writeln!(md, "## Convex-Neural RRT* per set\n")?;
    writeln!(
        md,
        "| set | profile | success | length / LTA* | time (ms, median) | planning (ms, median) | LTA* time (ms, median) | waypoint recall |\n|---|---|---|---|---|---|---|---|"
    )?;
    for set in &sets {
        let lta: Vec<&ReliabilityRun> = optimum.iter().filter(|r| &r.set == set).collect();
        let lta_time = median(lta.iter().map(|r| 1e3 * r.time_s).collect());
        let recall = crate::reliability::recall_of(&coverage, |c| &c.set == set);
        for &profile in &args.profiles {
            let label = format!("{} ({profile})", PlannerKind::ConvexNeuralRrtStar);
            let mine: Vec<&ReliabilityRun> = runs
                .iter()
                .filter(|r| &r.set == set && r.variant == label)
                .collect();
            if mine.is_empty() {
                continue;
            }
            let r = row(&mine);
            writeln!(
                md,
                "| {set} | {profile} | {:.1}% | {} | {} | {} | {} | {} |",
                100.0 * r.success,
                fmt_value(r.ratio, 4),
                fmt_value(r.time_ms, 2),
                fmt_value(r.planning_ms, 2),
                fmt_value(lta_time, 2),
                fmt_value(recall, 3),
            )?;
        }
    }
    for set in &sets {
        writeln!(md, "\n## {set}\n")?;
        writeln!(md, "{HEADER}")?;
        for v in &variants {
            if v.label.contains("(practical, ") {
                continue;
            }
            let mine: Vec<&ReliabilityRun> = runs
                .iter()
                .filter(|r| &r.set == set && r.variant == v.label)
                .collect();
            table_row(&mut md, &v.label, &row(&mine))?;
        }
        let lta: Vec<&ReliabilityRun> = optimum.iter().filter(|r| &r.set == set).collect();
        table_row(&mut md, "lta-star", &row(&lta))?;
    }
    let stem = match (collection, args.mask_source) {
        (Collection::Eval, MaskSource::Model) => "practical",
        (Collection::Tune, MaskSource::Model) => "practical-tune",
        (Collection::Eval, MaskSource::Label) => "practical-label",
        (Collection::Tune, MaskSource::Label) => "practical-tune-label",
    };
    if args.ablate {
        let mut ab = heading(
            "Convex-Neural RRT*'s practical profile, one ingredient off at a time",
            &format!("`{command}`"),
        );
        writeln!(
            ab,
            "The full profile: {}. Each row switches one ingredient off; all sets together, then per set. {} seeds per problem.\n",
            settings_text(&settings),
            args.seeds
        )?;
        let practical_label = format!("{} (practical)", PlannerKind::ConvexNeuralRrtStar);
        let rows: Vec<&Variant> = variants
            .iter()
            .filter(|v| {
                v.kind == PlannerKind::ConvexNeuralRrtStar && v.profile == Profile::Practical
            })
            .collect();
        writeln!(ab, "## All sets\n\n{HEADER}")?;
        for v in &rows {
            let mine: Vec<&ReliabilityRun> = runs.iter().filter(|r| r.variant == v.label).collect();
            table_row(
                &mut ab,
                &v.label.replace(&practical_label, "full practical profile"),
                &row(&mine),
            )?;
        }
        for set in &sets {
            writeln!(ab, "\n## {set}\n\n{HEADER}")?;
            for v in &rows {
                let mine: Vec<&ReliabilityRun> = runs
                    .iter()
                    .filter(|r| &r.set == set && r.variant == v.label)
                    .collect();
                table_row(
                    &mut ab,
                    &v.label.replace(&practical_label, "full practical profile"),
                    &row(&mine),
                )?;
            }
        }
        save(&args.out, &format!("{stem}-ablation.md"), &ab)?;
        print!("{ab}");
    }
    save(&args.out, &format!("{stem}.md"), &md)?;
    let json = serde_json::json!({
        "provenance": provenance(),
        "command": command,
        "runs": runs,
        "lta_star": optimum,
        "coverage": coverage,
    });
    save(
        &args.out,
        &format!("{stem}.json"),
        serde_json::to_string(&json)?,
    )?;
    print!("{md}");
    Ok(())
}

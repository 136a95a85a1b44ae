//! `cnrrt-bench gap`: the model's paper-profile gap to the label on a larger held-out sample
//! (docs/results/gap-wide/).
//!
//! The committed evaluation sets hold 6 maps per fixture density and 20 per family, so the
//! interval of a per-set gap, which takes the problem as its unit, stays wide at any number
//! of seeds. This draws `--maps` fresh maps per density and family from seeds no training
//! set, tuning collection or committed file uses (the city crops from the evaluation
//! cities, Boston and Paris), and measures Convex-Neural RRT*'s paper-profile success with
//! the model's waypoint region and with the LTA* label, paired by problem and seed.
use super::Failure;
use super::guidance::{outcome, paired_gap, sets_of};
use crate::reliability::{
    EVAL_CITIES, MaskSource, ReliabilityResult, Variant, city_of_file, held_out_sample, recall_of,
    run_reliability,
};
use crate::report::{fmt_points, fmt_value, provenance, save};
use cnrrt::{PlannerKind, Predictor, Profile};
use std::fmt::Write as _;
use std::path::PathBuf;

/// The first seed of the sample: past every seed range the project draws elsewhere (the
/// dataset's 10 000–12 499, the tuning collection's 50 000–76 999, `large-896`'s 86 000+),
/// and below `scripts/region_walk_probe.py`'s 91 001 for up to 1 000 maps per set.
pub const FIRST_SEED: u64 = 90_000;

/// The command line of `cnrrt-bench gap`.
#[derive(Clone, Debug, clap::Args)]
pub struct GapArgs {
    /// Guidance models (comma-separated ONNX files): the first gets the detailed table, every
    /// one a column of the summary (for example one network exported at several operating
    /// points).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "fixtures/models/guidance.onnx"
    )]
    pub models: Vec<PathBuf>,
    /// Maps per density and per family.
    #[arg(long, default_value_t = 200)]
    pub maps: usize,
    /// Seeds per problem.
    #[arg(long, default_value_t = 20)]
    pub seeds: u64,
    /// The seed of each set's first map (the sample must not meet a seed used elsewhere).
    #[arg(long, default_value_t = FIRST_SEED)]
    pub first_seed: u64,
    /// Gate every model's waypoint region by the octile walk: clear it where the query's
    /// octile walk byte is below this (`cnrrt_predict::Predictor::with_octile_gate`; 0: no
    /// gate).
    #[arg(long, default_value_t = 0)]
    pub octile_gate: u8,
    /// The script that makes the models and runs this, named beside the command in the
    /// output.
    #[arg(long)]
    pub made_by: Option<String>,
    /// Output folder for gap.md and gap.json.
    #[arg(long, default_value = "docs/results/gap-wide")]
    pub out: PathBuf,
}

/// The extra set that holds the city crops of `city` (`city-crop (Boston)`).
fn city_set(city: &str) -> String {
    format!("city-crop ({city})")
}

/// `result` with every city crop's runs and coverage also filed under its city's set, so
/// each evaluation city gets a row of its own beside the family's.
fn with_city_sets(mut result: ReliabilityResult) -> ReliabilityResult {
    let city_of = |problem: &str| {
        let city = problem.strip_prefix("city-crop/")?.split('/').next()?;
        Some(city_set(city))
    };
    let runs: Vec<_> = (result.runs.iter())
        .filter_map(|r| city_of(&r.problem).map(|set| (set, r)))
        .map(|(set, r)| crate::reliability::ReliabilityRun { set, ..r.clone() })
        .collect();
    let coverage: Vec<_> = (result.coverage.iter())
        .filter_map(|c| city_of(&c.problem).map(|set| (set, c)))
        .map(|(set, c)| crate::reliability::Coverage { set, ..c.clone() })
        .collect();
    result.runs.extend(runs);
    result.coverage.extend(coverage);
    result
}

/// Per problem: its set, LTA* waypoints and label successes, and each model's covered
/// waypoints and successes (out of `seeds`): all the tables are computed from these.
fn per_problem(
    problems: &[crate::reliability::SetProblem],
    results: &[ReliabilityResult],
    label: &ReliabilityResult,
    seeds: u64,
) -> Vec<serde_json::Value> {
    use std::collections::HashMap;
    fn count(r: &ReliabilityResult) -> HashMap<(&str, &str), usize> {
        let mut counts: HashMap<(&str, &str), usize> = HashMap::new();
        for run in r.runs.iter().filter(|run| run.success) {
            *counts
                .entry((run.set.as_str(), run.problem.as_str()))
                .or_default() += 1;
        }
        counts
    }
    let (label_counts, model_counts): (_, Vec<_>) =
        (count(label), results.iter().map(count).collect());
    let successes = |counts: &HashMap<(&str, &str), usize>, set: &str, problem: &str| {
        counts.get(&(set, problem)).copied().unwrap_or(0)
    };
    problems
        .iter()
        .map(|p| {
            let coverage = |r: &ReliabilityResult| {
                (r.coverage.iter())
                    .find(|c| c.set == p.set && c.problem == p.name)
                    .cloned()
            };
            serde_json::json!({
                "set": p.set,
                "problem": p.name,
                "seeds": seeds,
                "waypoints": coverage(label).map(|c| c.waypoints),
                "label_successes": successes(&label_counts, &p.set, &p.name),
                "models": (results.iter().zip(&model_counts))
                    .map(|(r, counts)| serde_json::json!({
                        "covered": coverage(r).map(|c| c.covered),
                        "successes": successes(counts, &p.set, &p.name),
                    }))
                    .collect::<Vec<_>>(),
            })
        })
        .collect()
}

/// Runs the comparison and writes gap.md and gap.json.
pub fn gap(args: GapArgs) -> Result<(), Failure> {
    if args.maps < 2 || args.seeds == 0 {
        return Err(format!(
            "--maps {} --seeds {}: expected at least 2 maps per set (an interval needs two \
             problems) and at least 1 seed",
            args.maps, args.seeds
        )
        .into());
    }
    if args.models.is_empty() {
        return Err("no models given; expected --models a.onnx,b.onnx".into());
    }
    let problems = held_out_sample(args.maps, args.first_seed)?;
    let variant = Variant::new(PlannerKind::ConvexNeuralRrtStar, Profile::Paper);
    let variants = [variant.clone()];
    let run = |predictor: &Predictor, source: MaskSource| {
        let bar = cnrrt_dataset::progress_bar(problems.len() * args.seeds as usize, "runs");
        let result = run_reliability(&problems, &variants, args.seeds, predictor, source, |d| {
            bar.set_position(d as u64)
        });
        bar.finish_and_clear();
        result
    };
    let results: Vec<ReliabilityResult> = (args.models.iter())
        .map(|path| {
            Ok(with_city_sets(run(
                &Predictor::load(path)?.with_octile_gate(args.octile_gate),
                MaskSource::Model,
            )?))
        })
        .collect::<Result<_, Failure>>()?;
    // The label run needs no model; any loaded predictor serves the call.
    let label = with_city_sets(run(&Predictor::load(&args.models[0])?, MaskSource::Label)?);
    let mut sets = sets_of(&problems);
    sets.extend(EVAL_CITIES.iter().map(|file| city_set(city_of_file(file))));
    let model = &results[0];
    let models: Vec<String> = args
        .models
        .iter()
        .map(|m| m.display().to_string())
        .collect();

    let mut command = format!(
        "cargo run --release -p cnrrt-bench -- gap --models {} --maps {} --seeds {} --first-seed {}",
        models.join(","),
        args.maps,
        args.seeds,
        args.first_seed,
    );
    if args.octile_gate > 0 {
        command.push_str(&format!(" --octile-gate {}", args.octile_gate));
    }
    if let Some(script) = &args.made_by {
        command.push_str(&format!(" --made-by {script}"));
    }
    command.push_str(&format!(" --out {}", args.out.display()));
    let maker = match &args.made_by {
        Some(script) => format!(" (`{script}` makes the models and runs this)"),
        None => String::new(),
    };
    let mut md = String::new();
    writeln!(
        md,
        "# The model against the label on a larger held-out sample\n\nRegenerate: `{command}`{maker}.\n\nMachine: {}.\n",
        provenance()
    )?;
    writeln!(
        md,
        "Convex-Neural RRT* under the paper profile with `{}`'s waypoint region{} and with the LTA* label as the region, on {} maps per fixture density and per family drawn from seeds {}–{} (no training set, tuning collection or committed file uses them), margin 2; the city crops are cut from the evaluation cities, Boston and Paris, in turn, and each city also has a row of its own. {} seeds per problem; each model run is paired with the label run of the same problem and seed. The gap is the mean over the problems of each problem's mean paired difference, ± the half-width of its 95 % interval with the problem as the unit (Student's t), as in `guidance.md`'s per-set table. Waypoint recall: the share of LTA* intermediate waypoints inside the model's waypoint region at threshold 0.5. The last two columns split each set's problems by whether the model's region covers every LTA* waypoint: the gap of the first group is the cost of the region's extra corners (and the wider hull they span), the second's that of a missed waypoint too; each is the mean over its problems, as the gap.\n",
        models[0],
        if args.octile_gate > 0 {
            format!(
                " (every model's region gated by the octile walk: cleared where its byte is below {})",
                args.octile_gate
            )
        } else {
            String::new()
        },
        args.maps,
        args.first_seed,
        args.first_seed + args.maps as u64 - 1,
        args.seeds,
    )?;
    writeln!(
        md,
        "| set | waypoint recall | paper: model | paper: label | paper gap (points) | ± (95 %) | problems (pairs) | gap where the region covers every waypoint (problems) | gap where it misses one (problems) |\n|---|---|---|---|---|---|---|---|---|"
    )?;
    // Where the gap comes from: problems whose region covers every LTA* waypoint (what
    // remains is the region's extra corners and hull) and those where it misses one.
    let covered_all: std::collections::HashSet<&str> = model
        .coverage
        .iter()
        .filter(|c| c.covered == c.waypoints)
        .map(|c| c.problem.as_str())
        .collect();
    let only = |keep_covered: bool| ReliabilityResult {
        runs: (model.runs.iter())
            .filter(|r| covered_all.contains(r.problem.as_str()) == keep_covered)
            .cloned()
            .collect(),
        ..Default::default()
    };
    let (model_covered, model_missed) = (only(true), only(false));
    let mut rows = Vec::new();
    for set in &sets {
        let here = |s: &str| s == set;
        let (with_model, _) = outcome(model, &variant.label, here);
        let (with_label, _) = outcome(&label, &variant.label, here);
        let (gap, half_width, pairs, count) = paired_gap(model, &label, &variant.label, here);
        let recall = recall_of(&model.coverage, |c| &c.set == set);
        let part = |runs: &ReliabilityResult| {
            let (gap, _, _, count) = paired_gap(runs, &label, &variant.label, here);
            (count > 0).then_some((gap, count))
        };
        let (covered, missed) = (part(&model_covered), part(&model_missed));
        let cell = |p: Option<(f64, usize)>| match p {
            Some((gap, count)) => format!("{} ({count})", fmt_points(gap)),
            None => "– (0)".to_string(),
        };
        writeln!(
            md,
            "| {set} | {} | {:.1}% | {:.1}% | {} | {} | {count} ({pairs}) | {} | {} |",
            fmt_value(recall, 3),
            100.0 * with_model,
            100.0 * with_label,
            fmt_points(gap),
            fmt_value(half_width.map(|h| 100.0 * h), 1),
            cell(covered),
            cell(missed),
        )?;
        rows.push(serde_json::json!({
            "set": set,
            "waypoint_recall": recall,
            "paper_success_model": with_model,
            "paper_success_label": with_label,
            "gap": gap,
            "half_width_95": half_width,
            "problems": count,
            "pairs": pairs,
            "gap_every_waypoint_covered": covered.map(|(g, n)| serde_json::json!({"gap": g, "problems": n})),
            "gap_a_waypoint_missed": missed.map(|(g, n)| serde_json::json!({"gap": g, "problems": n})),
        }));
    }
    if results.len() > 1 {
        writeln!(
            md,
            "\n## Every model: waypoint recall / paper gap ± (95 %) in points\n"
        )?;
        write!(md, "| set |")?;
        for m in &models {
            write!(md, " `{m}` |")?;
        }
        writeln!(md, "\n|---|{}", "---|".repeat(models.len()))?;
        for set in &sets {
            let here = |s: &str| s == set;
            write!(md, "| {set} |")?;
            for result in &results {
                let recall = recall_of(&result.coverage, |c| &c.set == set);
                let (gap, half_width, _, _) = paired_gap(result, &label, &variant.label, here);
                write!(
                    md,
                    " {} / {} ± {} |",
                    fmt_value(recall, 3),
                    fmt_points(gap),
                    fmt_value(half_width.map(|h| 100.0 * h), 1)
                )?;
            }
            writeln!(md)?;
        }
    }
    let json = serde_json::json!({
        "command": command,
        "provenance": provenance(),
        "models": models,
        "maps_per_set": args.maps,
        "seeds": args.seeds,
        "first_seed": args.first_seed,
        "octile_gate": args.octile_gate,
        "sets": rows,
        "problems": per_problem(&problems, &results, &label, args.seeds),
    });
    save(&args.out, "gap.md", &md)?;
    save(&args.out, "gap.json", serde_json::to_string(&json)?)?;
    print!("{md}");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sample_has_every_density_and_family_with_distinct_maps() {
        let problems = held_out_sample(3, FIRST_SEED).unwrap();
        let sets = sets_of(&problems);
        assert_eq!(
            sets,
            [
                "sparse",
                "medium",
                "hard",
                "thin-walls",
                "maze",
                "curved",
                "rooms",
                "city-crop"
            ]
        );
        assert_eq!(problems.len(), 3 * sets.len());
        // Each problem is a map of its own: no two share their planning grid.
        crate::reliability::assert_distinct_maps(&problems);
    }

    #[test]
    fn a_city_crop_is_also_filed_under_its_city_and_counted_once_per_set() {
        use crate::reliability::{Coverage, ReliabilityRun};
        let run = |set: &str, problem: &str, seed: u64, success: bool| ReliabilityRun {
            set: set.into(),
            problem: problem.into(),
            variant: "v".into(),
            seed,
            success,
            valid: true,
            ratio: None,
            smoothness: None,
            time_s: 0.0,
            inference_s: None,
        };
        let cover = |set: &str, problem: &str, covered| Coverage {
            set: set.into(),
            problem: problem.into(),
            covered,
            waypoints: 4,
        };
        let result = with_city_sets(ReliabilityResult {
            runs: vec![
                run("city-crop", "city-crop/Boston/1", 0, true),
                run("city-crop", "city-crop/Paris/2", 0, false),
                run("maze", "maze/1", 0, true),
            ],
            coverage: vec![
                cover("city-crop", "city-crop/Boston/1", 4),
                cover("city-crop", "city-crop/Paris/2", 2),
                cover("maze", "maze/1", 3),
            ],
            optimum: Vec::new(),
        });
        let in_set = |set: &str| result.runs.iter().filter(|r| r.set == set).count();
        assert_eq!(
            [
                in_set("city-crop"),
                in_set("city-crop (Boston)"),
                in_set("city-crop (Paris)")
            ],
            [2, 1, 1]
        );
        assert_eq!(in_set("maze"), 1);
        assert_eq!(result.runs.len(), 5);
        assert_eq!(
            recall_of(&result.coverage, |c| c.set == "city-crop"),
            Some(0.75)
        );
        assert_eq!(
            recall_of(&result.coverage, |c| c.set == "city-crop (Paris)"),
            Some(0.5)
        );
        let (success, _) = outcome(&result, "v", |s| s == "city-crop (Boston)");
        assert_eq!(success, 1.0);
    }
}

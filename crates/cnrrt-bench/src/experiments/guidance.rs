//! `cnrrt-bench guidance`: guidance models compared (docs/results/guidance.md).
//!
//! For each model: file size, load time, warm inference on a 224 × 224 map, the first
//! inference in a fresh process, the waypoint recall on the fixtures and on each evaluation
//! family, and Convex-Neural RRT*'s success and length under both profiles, with the LTA*
//! label as the oracle row. For the first model, the frame policies for maps larger than 224
//! on the Moving AI street maps.
use super::Failure;
use crate::reliability::{
    Collection, MaskSource, ReliabilityResult, SetProblem, Variant, collection_problems, median,
    recall_of, run_reliability,
};
use crate::report::{fmt_points, fmt_value, provenance, save};
use cnrrt::{FramePolicy, PlannerKind, Predictor, Profile};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The command line of `cnrrt-bench guidance`.
#[derive(Clone, Debug, clap::Args)]
pub struct GuidanceArgs {
    /// Models to compare (comma-separated ONNX files). The first is the one the frame-policy
    /// table measures.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "fixtures/models/guidance.onnx"
    )]
    pub models: Vec<PathBuf>,
    /// Seeds per planner and problem.
    #[arg(long, default_value_t = 5)]
    pub seeds: u64,
    /// `eval` (the committed sets: the figures to report) or `tune` (generated from seeds of
    /// their own, 20 maps per set: for choosing a model or its operating point).
    #[arg(long, default_value = "eval")]
    pub collection: Collection,
    /// Frame policies for maps larger than 224 (comma-separated: squash, native, native:N,
    /// auto, auto:S, detail, detail:N:B:T).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "squash,native:512,native:1024,auto"
    )]
    pub frames: Vec<FramePolicy>,
    /// Fresh processes per model for the first-inference figure.
    #[arg(long, default_value_t = 7)]
    pub processes: usize,
    /// Output folder for guidance.md and guidance.json.
    #[arg(long, default_value = "docs/results")]
    pub out: PathBuf,
    /// The script that makes the models and runs this comparison, named beside the command
    /// in the output (default: `scripts/train_candidates.sh` for `eval`,
    /// `scripts/three_scales.sh` for `tune`).
    #[arg(long)]
    pub made_by: Option<String>,
}

/// What one fresh process measured: load, then two inferences on the same map.
#[derive(Clone, Copy, Debug, serde::Serialize, serde::Deserialize)]
pub struct FreshProcess {
    /// Seconds to load and optimise the model (warm-up run included).
    pub load_s: f64,
    /// Seconds of the process's first inference.
    pub first_s: f64,
    /// Seconds of its second.
    pub second_s: f64,
}

/// The 224 × 224 query the speed figures use: the first hard fixture.
fn speed_query() -> Result<crate::Posed, Failure> {
    crate::fixture_problems(crate::reliability::fixtures_root().join("maps"))?
        .into_iter()
        .find(|p| p.density == cnrrt::grid::generate::Density::Hard)
        .map(|p| p.posed)
        .ok_or_else(|| "no hard fixture in fixtures/maps".into())
}

/// Loads `model`, predicts twice on the speed query and returns the times: run in a fresh
/// process by `cnrrt-bench first-inference`.
pub fn first_inference(model: &Path) -> Result<FreshProcess, Failure> {
    let q = &speed_query()?;
    let predictor = Predictor::load(model)?;
    let time = || -> Result<f64, Failure> {
        let t = Instant::now();
        predictor.predict(q.planning(), &q.problem.start, &q.problem.goal)?;
        Ok(t.elapsed().as_secs_f64())
    };
    let first_s = time()?;
    let second_s = time()?;
    Ok(FreshProcess {
        load_s: predictor.load_time().as_secs_f64(),
        first_s,
        second_s,
    })
}

/// Spawns `cnrrt-bench first-inference` `n` times and returns the processes' figures.
fn fresh_processes(model: &Path, n: usize) -> Result<Vec<FreshProcess>, Failure> {
    let exe = std::env::current_exe()?;
    (0..n)
        .map(|_| {
            let out = std::process::Command::new(&exe)
                .arg("first-inference")
                .arg("--model")
                .arg(model)
                .output()?;
            if !out.status.success() {
                return Err(format!(
                    "first-inference on {} failed: {}",
                    model.display(),
                    String::from_utf8_lossy(&out.stderr).trim()
                )
                .into());
            }
            Ok(serde_json::from_slice(&out.stdout)?)
        })
        .collect()
}

/// One model's speed figures (milliseconds, medians).
#[derive(Clone, Debug, serde::Serialize)]
struct Speed {
    file_mb: f64,
    load_ms: f64,
    warm_ms: f64,
    fresh_load_ms: f64,
    fresh_first_ms: f64,
    /// A whole `cnrrt plan --planner convex-neural-rrt-star` process and its inference.
    cli: Option<CliCall>,
}

/// Medians over processes of one `cnrrt plan` call on the speed query.
#[derive(Clone, Copy, Debug, serde::Serialize)]
struct CliCall {
    convex_wall_ms: f64,
    convex_inference_ms: f64,
    lta_wall_ms: f64,
}

/// Times whole `cnrrt plan` processes (the binary next to this one, built by
/// `cargo build --release -p cnrrt-cli`); `None` when it is not there.
fn cli_calls(model: &Path, n: usize) -> Result<Option<CliCall>, Failure> {
    let exe = std::env::current_exe()?;
    let cli = exe.with_file_name(format!("cnrrt{}", std::env::consts::EXE_SUFFIX));
    if !cli.exists() {
        eprintln!("{} not found: no `cnrrt plan` timings", cli.display());
        return Ok(None);
    }
    let map = crate::reliability::fixtures_root().join("maps/hard/map1.png");
    let call = |planner: &str| -> Result<(f64, Option<f64>), Failure> {
        let started = Instant::now();
        let out = std::process::Command::new(&cli)
            .args([
                "plan",
                "--start",
                "82,26",
                "--goal",
                "206,116",
                "--json",
                "--planner",
            ])
            .arg(planner)
            .arg("--map")
            .arg(&map)
            .arg("--model")
            .arg(model)
            .output()?;
        let wall = 1e3 * started.elapsed().as_secs_f64();
        if !out.status.success() {
            return Err(format!(
                "cnrrt plan failed: {}",
                String::from_utf8_lossy(&out.stderr).trim()
            )
            .into());
        }
        let json: serde_json::Value = serde_json::from_slice(&out.stdout)?;
        Ok((wall, json["inference_s"].as_f64().map(|s| 1e3 * s)))
    };
    let (mut wall, mut inference, mut lta) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..n {
        let (w, i) = call("convex-neural-rrt-star")?;
        wall.push(w);
        inference.extend(i);
        lta.push(call("lta-star")?.0);
    }
    let ms = |v: Vec<f64>| median(v).unwrap_or(f64::NAN);
    Ok(Some(CliCall {
        convex_wall_ms: ms(wall),
        convex_inference_ms: ms(inference),
        lta_wall_ms: ms(lta),
    }))
}

/// The speed figures, and the predictor they timed (for the planning runs).
fn speed(model: &Path, processes: usize) -> Result<(Speed, Predictor), Failure> {
    let q = &speed_query()?;
    let loads: Vec<f64> = (0..5)
        .map(|_| Predictor::load(model).map(|p| 1e3 * p.load_time().as_secs_f64()))
        .collect::<Result<_, _>>()?;
    let predictor = Predictor::load(model)?;
    let mut warm = Vec::new();
    for _ in 0..40 {
        let t = Instant::now();
        predictor.predict(q.planning(), &q.problem.start, &q.problem.goal)?;
        warm.push(1e3 * t.elapsed().as_secs_f64());
    }
    let fresh = fresh_processes(model, processes)?;
    let cli = cli_calls(model, processes)?;
    let ms = |v: Vec<f64>| median(v).unwrap_or(f64::NAN);
    let speed = Speed {
        file_mb: std::fs::metadata(model)?.len() as f64 / 1e6,
        load_ms: ms(loads),
        warm_ms: ms(warm),
        fresh_load_ms: ms(fresh.iter().map(|f| 1e3 * f.load_s).collect()),
        fresh_first_ms: ms(fresh.iter().map(|f| 1e3 * f.first_s).collect()),
        cli,
    };
    Ok((speed, predictor))
}

fn convex_variants() -> Vec<Variant> {
    Profile::ALL
        .iter()
        .map(|&p| Variant::new(PlannerKind::ConvexNeuralRrtStar, p))
        .collect()
}

/// Success share and mean length / LTA* of the runs of `label` in sets `keep` selects.
pub(crate) fn outcome(
    result: &ReliabilityResult,
    label: &str,
    keep: impl Fn(&str) -> bool,
) -> (f64, Option<f64>) {
    let mine: Vec<_> = result
        .runs
        .iter()
        .filter(|r| r.variant == label && keep(&r.set))
        .collect();
    let ok: Vec<f64> = mine
        .iter()
        .filter(|r| r.success)
        .filter_map(|r| r.ratio)
        .collect();
    let success = mine.iter().filter(|r| r.success).count() as f64 / mine.len().max(1) as f64;
    let ratio = cnrrt::core::mean_std(&ok).map(|(mean, _)| mean);
    (success, ratio)
}

/// The paired success gap of `model` over `label` for the runs of variant `variant` in the
/// sets `keep` accepts: each model run is matched with the label run of the same problem and
/// seed. The seeds of one map are not independent samples of the set, so the interval takes
/// the problem as its unit: the gap is the mean over problems of each problem's mean paired
/// difference, and the half-width of its 95 % interval is Student's t over the problems
/// times their standard error (`None` with fewer than two problems). Returns the gap (a
/// share, model minus label), that half-width, the pairs and the problems.
pub(crate) fn paired_gap(
    model: &ReliabilityResult,
    label: &ReliabilityResult,
    variant: &str,
    keep: impl Fn(&str) -> bool,
) -> (f64, Option<f64>, usize, usize) {
    let label_runs: std::collections::HashMap<(&str, u64), bool> = label
        .runs
        .iter()
        .filter(|r| r.variant == variant)
        .map(|r| ((r.problem.as_str(), r.seed), r.success))
        .collect();
    let mut by_problem: Vec<(&str, Vec<f64>)> = Vec::new();
    let mut pairs = 0;
    for m in model
        .runs
        .iter()
        .filter(|r| r.variant == variant && keep(&r.set))
    {
        let Some(&label_success) = label_runs.get(&(m.problem.as_str(), m.seed)) else {
            continue;
        };
        let d = f64::from(u8::from(m.success)) - f64::from(u8::from(label_success));
        match by_problem.iter_mut().find(|(p, _)| *p == m.problem) {
            Some((_, ds)) => ds.push(d),
            None => by_problem.push((&m.problem, vec![d])),
        }
        pairs += 1;
    }
    let means: Vec<f64> = by_problem
        .iter()
        .map(|(_, ds)| ds.iter().sum::<f64>() / ds.len() as f64)
        .collect();
    let problems = means.len();
    if problems == 0 {
        return (0.0, None, 0, 0);
    }
    let gap = means.iter().sum::<f64>() / problems as f64;
    let half_width = (problems >= 2).then(|| {
        let variance = means.iter().map(|d| (d - gap).powi(2)).sum::<f64>() / (problems - 1) as f64;
        student_t_975(problems - 1) * (variance / problems as f64).sqrt()
    });
    (gap, half_width, pairs, problems)
}

/// The 97.5 % quantile of Student's t with `df` degrees of freedom: tabulated to 30, then
/// two Cornish–Fisher terms (within 0.001 of the exact value there).
fn student_t_975(df: usize) -> f64 {
    const TABLE: [f64; 30] = [
        12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
        2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
        2.052, 2.048, 2.045, 2.042,
    ];
    match df {
        0 => f64::INFINITY,
        1..=30 => TABLE[df - 1],
        _ => {
            let v = df as f64;
            1.959_964 + 2.372_4 / v + 2.822_6 / (v * v)
        }
    }
}

/// The set names of `problems`, in their first order.
pub(crate) fn sets_of(problems: &[SetProblem]) -> Vec<String> {
    let mut sets: Vec<String> = Vec::new();
    for p in problems {
        if !sets.contains(&p.set) {
            sets.push(p.set.clone());
        }
    }
    sets
}

/// Runs the comparison and writes guidance.md and guidance.json.
pub fn guidance(args: GuidanceArgs) -> Result<(), Failure> {
    if args.models.is_empty() {
        return Err("no models given; expected --models a.onnx,b.onnx".into());
    }
    let collection = args.collection;
    let all = collection_problems(collection, 20, 10)?;
    let (large, small): (Vec<SetProblem>, Vec<SetProblem>) =
        all.into_iter().partition(super::frames::is_large);
    let sets = sets_of(&small);
    let variants = convex_variants();
    let label_of = |p: Profile| format!("{} ({p})", PlannerKind::ConvexNeuralRrtStar);
    let is_family = |s: &str| !s.starts_with("fixtures");
    let is_fixture = |s: &str| s.starts_with("fixtures");

    let mut md = String::new();
    let mut json = serde_json::Map::new();
    let models: Vec<String> = args
        .models
        .iter()
        .map(|m| m.display().to_string())
        .collect();
    let frames: Vec<String> = args.frames.iter().map(|f| f.to_string()).collect();
    let mut command = format!(
        "cargo run --release -p cnrrt-bench -- guidance --models {} --seeds {} --collection {} --frames {} --processes {}",
        models.join(","),
        args.seeds,
        args.collection,
        frames.join(","),
        args.processes
    );
    if let Some(script) = &args.made_by {
        command.push_str(&format!(" --made-by {script}"));
    }
    command.push_str(&format!(" --out {}", args.out.display()));
    writeln!(
        md,
        "# Guidance models compared ({} collection)\n",
        args.collection
    )?;
    let maker = match (&args.made_by, args.collection) {
        (Some(script), _) => format!("`{script}` makes the models"),
        (None, Collection::Eval) => {
            "`scripts/train_candidates.sh` makes the models under `target/models/`".into()
        }
        (None, Collection::Tune) => {
            "`scripts/three_scales.sh` makes the models under `target/candidates/`".into()
        }
    };
    writeln!(md, "Regenerate: `{command}` ({maker} and runs this).\n")?;
    writeln!(md, "Machine: {}.\n", provenance())?;
    writeln!(
        md,
        "Speed on one 224 × 224 map (the first hard fixture), one core: load = reading, optimising and the warm-up run, in a fresh process and again in a process that has loaded it before (median of 5); warm = median of 40 inferences after load; fresh = the first inference in a new process (`cnrrt-bench first-inference`, median of {} processes). Waypoint recall: the share of LTA* intermediate waypoints inside the waypoint region at threshold 0.5, over the fixtures ({} problems) and over the five evaluation families ({} problems; the worst family in brackets). Convex-Neural RRT*: {} seeds per problem, fixtures and families together, length / LTA* over successful runs. The label row plans on the LTA* label itself (the oracle: no model error).\n",
        args.processes,
        small.iter().filter(|p| is_fixture(&p.set)).count(),
        small.iter().filter(|p| is_family(&p.set)).count(),
        args.seeds,
    )?;
    writeln!(
        md,
        "| model | file (MB) | load (ms): fresh process / again | warm inference (ms) | fresh-process first inference (ms) | recall, fixtures | recall, families (worst) | paper: success | paper: length / LTA* | practical: success | practical: length / LTA* |\n|---|---|---|---|---|---|---|---|---|---|---|"
    )?;
    let mut per_model = Vec::new();
    let mut speeds = Vec::new();
    for (i, model) in args.models.iter().enumerate() {
        eprintln!(
            "model {} of {}: {}",
            i + 1,
            args.models.len(),
            model.display()
        );
        let (speed, predictor) = speed(model, args.processes)?;
        let bar =
            cnrrt_dataset::progress_bar(small.len() * variants.len() * args.seeds as usize, "runs");
        let result = run_reliability(
            &small,
            &variants,
            args.seeds,
            &predictor,
            MaskSource::Model,
            |d| bar.set_position(d as u64),
        )?;
        bar.finish_and_clear();
        let worst = sets
            .iter()
            .filter(|s| is_family(s))
            .filter_map(|s| recall_of(&result.coverage, |c| &c.set == s))
            .reduce(f64::min);
        let (ps, pl) = outcome(&result, &label_of(Profile::Paper), |_| true);
        let (qs, ql) = outcome(&result, &label_of(Profile::Practical), |_| true);
        writeln!(
            md,
            "| `{}` | {:.1} | {:.1} / {:.1} | {:.2} | {:.2} | {} | {} ({}) | {:.1}% | {} | {:.1}% | {} |",
            model.display(),
            speed.file_mb,
            speed.fresh_load_ms,
            speed.load_ms,
            speed.warm_ms,
            speed.fresh_first_ms,
            fmt_value(recall_of(&result.coverage, |c| is_fixture(&c.set)), 3),
            fmt_value(recall_of(&result.coverage, |c| is_family(&c.set)), 3),
            fmt_value(worst, 3),
            100.0 * ps,
            fmt_value(pl, 4),
            100.0 * qs,
            fmt_value(ql, 4),
        )?;
        json.insert(
            model.display().to_string(),
            serde_json::json!({ "speed": speed, "runs": result.runs, "coverage": result.coverage }),
        );
        speeds.push((model.display().to_string(), speed));
        per_model.push(result);
    }
    let bar =
        cnrrt_dataset::progress_bar(small.len() * variants.len() * args.seeds as usize, "runs");
    let first = Predictor::load(&args.models[0])?;
    let label = run_reliability(
        &small,
        &variants,
        args.seeds,
        &first,
        MaskSource::Label,
        |d| bar.set_position(d as u64),
    )?;
    bar.finish_and_clear();
    let (ps, pl) = outcome(&label, &label_of(Profile::Paper), |_| true);
    let (qs, ql) = outcome(&label, &label_of(Profile::Practical), |_| true);
    writeln!(
        md,
        "| the LTA* label (oracle) | – | – | 0 | 0 | 1 | 1 (1) | {:.1}% | {} | {:.1}% | {} |",
        100.0 * ps,
        fmt_value(pl, 4),
        100.0 * qs,
        fmt_value(ql, 4)
    )?;
    json.insert("label".into(), serde_json::json!({ "runs": label.runs }));

    writeln!(
        md,
        "\n## One `cnrrt plan` call\n\nWhole processes of `cnrrt plan --json` on the same query (model load, corners, inference and planning; median of {} processes), with the inference time the JSON reports, and `--planner lta-star` beside it.\n",
        args.processes
    )?;
    writeln!(
        md,
        "| model | convex-neural-rrt-star call (ms) | its inference (ms) | lta-star call (ms) |\n|---|---|---|---|"
    )?;
    for (name, speed) in &speeds {
        match speed.cli {
            Some(c) => writeln!(
                md,
                "| `{name}` | {:.1} | {:.2} | {:.1} |",
                c.convex_wall_ms, c.convex_inference_ms, c.lta_wall_ms
            )?,
            None => writeln!(md, "| `{name}` | – | – | – |")?,
        }
    }
    writeln!(
        md,
        "\n## `{}` per set: the model against the label\n",
        args.models[0].display()
    )?;
    writeln!(
        md,
        "Convex-Neural RRT*'s success with the model's region and with the LTA* label as the region; the gap is the model's share of the failures. Each model run is paired with the label run of the same problem and seed. The seeds of one map are not independent samples of the set, so the gap is the mean over the problems of each problem's mean paired difference, and ± is the half-width of its 95 % interval with the problem as the unit (Student's t over the problems times their standard error): a gap inside it is not told apart from none by these problems.\n"
    )?;
    writeln!(
        md,
        "| set | waypoint recall | paper: model | paper: label | paper gap (points) | ± (95 %) | problems (pairs) | practical: model | practical: label |\n|---|---|---|---|---|---|---|---|---|"
    )?;
    let model_result = &per_model[0];
    for set in &sets {
        let here = |s: &str| s == set;
        let (pm, _) = outcome(model_result, &label_of(Profile::Paper), here);
        let (pla, _) = outcome(&label, &label_of(Profile::Paper), here);
        let (qm, _) = outcome(model_result, &label_of(Profile::Practical), here);
        let (qla, _) = outcome(&label, &label_of(Profile::Practical), here);
        let (gap, half_width, pairs, problems) =
            paired_gap(model_result, &label, &label_of(Profile::Paper), here);
        writeln!(
            md,
            "| {set} | {} | {:.1}% | {:.1}% | {} | {} | {problems} ({pairs}) | {:.1}% | {:.1}% |",
            fmt_value(recall_of(&model_result.coverage, |c| &c.set == set), 3),
            100.0 * pm,
            100.0 * pla,
            fmt_points(gap),
            fmt_value(half_width.map(|h| 100.0 * h), 1),
            100.0 * qm,
            100.0 * qla,
        )?;
    }

    // Frame policies on the street maps.
    writeln!(
        md,
        "\n## Maps larger than 224: frame policies for `{}`\n",
        args.models[0].display()
    )?;
    writeln!(
        md,
        "{} ({} queries per size, margin 0). Run natively: the share of queries the policy framed at a finer scale than squashing into 224 × 224. Inference is the median per query (its first run at a new frame size includes optimising the plan for that size); Neural RRT* and Neural Informed RRT* use the path region, Convex-Neural RRT* the waypoint region.\n",
        match collection {
            Collection::Eval =>
                "The Berlin street maps of `fixtures/movingai`, their longest queries. Berlin is a training city (the dataset crops 224 × 224 windows from its 256, 512 and 1024 maps), so these maps are not held out; Boston and Paris are (the city-crop family above)",
            Collection::Tune =>
                "The tuning collection's stand-ins for street maps: generated 224 planning grids scaled up 1×, 2× and 4× (`movingai-256`, `-512`, `-1024`, named after the street maps they stand in for: 224, 448 and 896 cells a side), and synthetic family maps drawn at 448 and 896 cells a side (`large-*`, margin 2)",
        },
        large.iter().filter(|p| p.set == "movingai-1024").count()
    )?;
    let frames_json = super::frames::frame_policy_table(
        &mut md,
        &args.models[0],
        &args.frames,
        &large,
        args.seeds,
    )?;
    json.insert("frames".into(), frames_json);
    json.insert("command".into(), command.into());
    json.insert("provenance".into(), provenance().into());
    let stem = match collection {
        Collection::Eval => "guidance",
        Collection::Tune => "guidance-tune",
    };
    save(&args.out, &format!("{stem}.md"), &md)?;
    let json = serde_json::to_string(&serde_json::Value::Object(json))?;
    save(&args.out, &format!("{stem}.json"), json)?;
    print!("{md}");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reliability::ReliabilityRun;

    fn runs(problem: &str, successes: [bool; 5]) -> Vec<ReliabilityRun> {
        successes
            .iter()
            .enumerate()
            .map(|(seed, &success)| ReliabilityRun {
                set: "s".into(),
                problem: problem.into(),
                variant: "v".into(),
                seed: seed as u64,
                success,
                valid: true,
                ratio: None,
                smoothness: None,
                time_s: 0.0,
                inference_s: None,
            })
            .collect()
    }

    fn result(problems: &[(&str, [bool; 5])]) -> ReliabilityResult {
        ReliabilityResult {
            runs: problems.iter().flat_map(|(p, s)| runs(p, *s)).collect(),
            optimum: Vec::new(),
            coverage: Vec::new(),
        }
    }

    #[test]
    fn the_paired_gap_takes_the_problem_as_its_unit() {
        let (t, f) = (true, false);
        // Per-problem mean differences 0.4, -0.2 and 0, worked out by hand: the gap is their
        // mean, 1/15, and the half-width t(0.975, 2) = 4.303 times sqrt(0.28/3/3).
        let model = result(&[("a", [t, t, t, t, f]), ("b", [f; 5]), ("c", [t; 5])]);
        let label = result(&[
            ("a", [t, t, f, f, f]),
            ("b", [f, f, f, f, t]),
            ("c", [t; 5]),
        ]);
        let (gap, half_width, pairs, problems) = paired_gap(&model, &label, "v", |_| true);
        assert!((gap - 1.0 / 15.0).abs() < 1e-12, "{gap}");
        let expected = 4.303 * (0.28_f64 / 3.0 / 3.0).sqrt();
        assert!(
            (half_width.unwrap() - expected).abs() < 1e-12,
            "{half_width:?}"
        );
        assert_eq!((pairs, problems), (15, 3));
        // One problem has no spread to measure.
        let single = paired_gap(
            &result(&[("a", [t; 5])]),
            &result(&[("a", [f; 5])]),
            "v",
            |_| true,
        );
        assert_eq!((single.0, single.1, single.3), (1.0, None, 1));
    }

    #[test]
    fn student_t_is_tabulated_and_then_approximated_closely() {
        assert_eq!(student_t_975(1), 12.706);
        assert_eq!(student_t_975(30), 2.042);
        // Exact 97.5 % quantiles at 31, 40 and 120 degrees of freedom.
        for (df, exact) in [(31, 2.0395), (40, 2.0211), (120, 1.9799)] {
            assert!((student_t_975(df) - exact).abs() < 0.001, "{df}");
        }
        assert!(student_t_975(0).is_infinite());
    }
}

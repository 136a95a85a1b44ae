//! `cnrrt-bench`: the experiments, written as tables under `docs/results/`.
//!
//! `cnrrt-bench quality` — the learned planners on the 18 fixture problems, 10 seeds each,
//! against the LTA* optimum (docs/results/neural-quality.md).
use clap::{Parser, Subcommand};
use cnrrt::PlannerKind;
use cnrrt::core::RrtStarConfig;
use cnrrt_bench::{
    DENSITIES, PAPER_PLANNERS, Protocol, Run, SAMPLING_PLANNERS, Stat, density_name,
    fixture_problems, progress_bar, provenance, run, summarise,
};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "cnrrt-bench",
    about = "cnrrt's experiments, written as Markdown and JSON tables"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Learned planners vs the LTA* optimum on the fixture maps (paper parameters).
    Quality {
        /// Seeds per planner and map.
        #[arg(long, default_value_t = 10)]
        seeds: u64,
        /// Guidance model (default: the facade's lookup).
        #[arg(long)]
        model: Option<PathBuf>,
        /// Output folder for neural-quality.md and neural-quality.json.
        #[arg(long, default_value = "docs/results")]
        out: PathBuf,
        /// Convex-Neural RRT*'s corner radius around the predicted region (cells).
        #[arg(long, default_value_t = cnrrt::DEFAULT_CORNER_RADIUS)]
        corner_radius: f64,
        /// Shortcut every RRT* path after planning (off in the paper).
        #[arg(long)]
        shortcut: bool,
        /// Convex-Neural RRT*: mix in uniform samples after this many iterations without a path.
        #[arg(long)]
        rescue_after: Option<usize>,
        /// Convex-Neural RRT*: the share of rescue samples once rescued.
        #[arg(long, default_value_t = 0.5)]
        rescue_share: f64,
        /// Convex-Neural RRT*: what the rescue samples (uniform or path-region).
        #[arg(long, default_value = "uniform")]
        rescue_region: cnrrt::RescueRegion,
        /// Convex-Neural RRT*'s alpha_pred.
        #[arg(long, default_value_t = 0.5)]
        alpha_pred: f64,
        /// Convex-Neural RRT*'s alpha_explore.
        #[arg(long, default_value_t = 0.2)]
        alpha_explore: f64,
    },
    /// The paper's Tables 1-3: 18 maps x 5 planners x seeds, per map and per difficulty
    /// (paper-tables.md, .csv, .json).
    Paper {
        /// Seeds per planner and map.
        #[arg(long, default_value_t = 10)]
        seeds: u64,
        /// Guidance model (default: the facade's lookup).
        #[arg(long)]
        model: Option<PathBuf>,
        /// Output folder.
        #[arg(long, default_value = "docs/results")]
        out: PathBuf,
    },
    /// Convergence curves (paper §4.4): best cost / LTA* optimum against iteration, per
    /// difficulty (convergence-<difficulty>.svg and convergence.md).
    Convergence {
        /// Seeds per planner and map.
        #[arg(long, default_value_t = 10)]
        seeds: u64,
        /// Iterations per run; Convex-Neural RRT*'s early stop is off so its curve runs as long.
        #[arg(long, default_value_t = 1000)]
        iterations: usize,
        /// Guidance model (default: the facade's lookup).
        #[arg(long)]
        model: Option<PathBuf>,
        /// Output folder.
        #[arg(long, default_value = "docs/results")]
        out: PathBuf,
    },
    /// Robustness to prediction noise (paper §4.5): Convex-Neural RRT* with shifted or deleted
    /// predicted corners, as percent change from the clean prediction (noise.md, noise.json).
    Noise {
        /// Seeds per setting and map.
        #[arg(long, default_value_t = 10)]
        seeds: u64,
        /// paper (the paper's experiment) or practical.
        #[arg(long, default_value = "paper")]
        profile: cnrrt::Profile,
        /// Guidance model (default: the facade's lookup).
        #[arg(long)]
        model: Option<PathBuf>,
        /// Output folder.
        #[arg(long, default_value = "docs/results")]
        out: PathBuf,
    },
    /// Sensitivity to alpha_pred x alpha_explore (paper §4.3) on generated maps
    /// (sensitivity.md and heatmaps sensitivity-<metric>-<difficulty>.svg).
    Sensitivity {
        /// Generated maps per difficulty.
        #[arg(long, default_value_t = 10)]
        maps: u64,
        /// Runs per setting and map.
        #[arg(long, default_value_t = 20)]
        runs: u64,
        /// Guidance model (default: the facade's lookup).
        #[arg(long)]
        model: Option<PathBuf>,
        /// Output folder.
        #[arg(long, default_value = "docs/results")]
        out: PathBuf,
    },
    /// Time and length on the Moving AI city maps at 256, 512 and 1024 cells a side
    /// (scaling.md, scaling-time.svg).
    Scaling {
        /// Folder with Berlin_0_{256,512,1024}.map and their .scen files.
        #[arg(long, default_value = "fixtures/movingai")]
        data: PathBuf,
        /// Queries per map (the longest of the .scen file, evenly spread over its last buckets).
        #[arg(long, default_value_t = 10)]
        queries: usize,
        /// Seeds per planner and query.
        #[arg(long, default_value_t = 3)]
        seeds: u64,
        /// Guidance model (default: the facade's lookup).
        #[arg(long)]
        model: Option<PathBuf>,
        /// Output folder.
        #[arg(long, default_value = "docs/results")]
        out: PathBuf,
    },
    /// Both profiles of the sampling planners over the fixtures, the map families and the
    /// Moving AI street maps, against LTA* (practical.md and practical.json; with --ablate
    /// also practical-ablation.md).
    Reliability(cnrrt_bench::reliability_report::ReliabilityArgs),
    /// Guidance models compared: speed, waypoint recall, Convex-Neural RRT* with each and with
    /// the label, and the frame policies on the street maps (guidance.md and guidance.json).
    Guidance(cnrrt_bench::guidance::GuidanceArgs),
    /// Loads a model and times its first two inferences in this fresh process (JSON on
    /// stdout; run by `guidance`).
    FirstInference {
        /// The ONNX model.
        #[arg(long)]
        model: PathBuf,
    },
    /// The seeded stress sweep (stress.md): every planner on generated problems across
    /// densities, margins and sizes, each result checked against the invariants of
    /// `cnrrt_bench::stress`; exits non-zero when any is broken.
    Stress {
        /// Problems to generate.
        #[arg(long, default_value_t = 10_000)]
        problems: usize,
        /// Seed of the first problem.
        #[arg(long, default_value_t = 900_000)]
        first_seed: u64,
        /// Iterations per sampling planner under the paper profile (the practical profile
        /// derives its own budget from each problem).
        #[arg(long, default_value_t = 500)]
        iterations: usize,
        /// Output folder.
        #[arg(long, default_value = "docs/results")]
        out: PathBuf,
    },
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(2);
        }
    };
    match execute(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn execute(cli: Cli) -> Result<(), Box<dyn std::error::Error>> {
    match cli.command {
        Command::Quality {
            seeds,
            model,
            out,
            corner_radius,
            shortcut,
            rescue_after,
            rescue_share,
            rescue_region,
            alpha_pred,
            alpha_explore,
        } => {
            let sampler = cnrrt::SamplerOptions {
                rescue_after,
                rescue_share,
                rescue_region,
                alpha_pred,
                alpha_explore,
                ..cnrrt::SamplerOptions::default()
            };
            quality(seeds, model, out, corner_radius, shortcut, sampler)
        }
        Command::Paper { seeds, model, out } => paper(seeds, model, out),
        Command::Convergence {
            seeds,
            iterations,
            model,
            out,
        } => convergence(seeds, iterations, model, out),
        Command::Noise {
            seeds,
            profile,
            model,
            out,
        } => noise(seeds, profile, model, out),
        Command::Sensitivity {
            maps,
            runs,
            model,
            out,
        } => sensitivity(maps, runs, model, out),
        Command::Scaling {
            data,
            queries,
            seeds,
            model,
            out,
        } => scaling(data, queries, seeds, model, out),
        Command::Reliability(args) => cnrrt_bench::reliability_report::reliability(args),
        Command::Guidance(args) => cnrrt_bench::guidance::guidance(args),
        Command::FirstInference { model } => {
            let figures = cnrrt_bench::guidance::first_inference(&model)?;
            println!("{}", serde_json::to_string(&figures)?);
            Ok(())
        }
        Command::Stress {
            problems,
            first_seed,
            iterations,
            out,
        } => stress(
            cnrrt_bench::stress::StressOptions {
                problems,
                first_seed,
                iterations,
                ..Default::default()
            },
            out,
        ),
    }
}

fn stress(
    options: cnrrt_bench::stress::StressOptions,
    out: PathBuf,
) -> Result<(), Box<dyn std::error::Error>> {
    use cnrrt_bench::stress::{StressOutcome, check_problem, stress_problem, stress_variants};
    use rayon::prelude::*;
    let planners = stress_variants();
    let started = std::time::Instant::now();
    let bar = progress_bar(options.problems);
    let outcomes: Vec<Option<StressOutcome>> = (0..options.problems)
        .into_par_iter()
        .map(|i| {
            let o = stress_problem(&options, i)
                .map(|p| check_problem(&p, &planners, options.iterations));
            bar.inc(1);
            o
        })
        .collect();
    bar.finish_and_clear();
    let wall = started.elapsed();
    let skipped = outcomes.iter().filter(|o| o.is_none()).count();
    let outcomes: Vec<StressOutcome> = outcomes.into_iter().flatten().collect();
    let violations: Vec<&String> = outcomes.iter().flat_map(|o| &o.violations).collect();
    let mut md = String::new();
    md.push_str("# Stress sweep\n\n");
    md.push_str(&format!(
        "Command: `cargo run --release -p cnrrt-bench -- stress --problems {} --first-seed {} --iterations {}`\n\n",
        options.problems, options.first_seed, options.iterations
    ));
    let machine = provenance().replace("runs one at a time", "problems in parallel on all cores");
    md.push_str(&format!("Machine: {machine}\n\n"));
    md.push_str(&format!(
        "{} problems generated ({} skipped: the map had no valid endpoint under the margin), \
         {} planner runs, **{} broken invariants**; wall time {:.0} s on all cores.\n\n",
        outcomes.len(),
        skipped,
        outcomes.len() * planners.len(),
        violations.len(),
        wall.as_secs_f64()
    ));
    md.push_str(
        "Maps: the benchmark generator at 32, 64 and 96 cells a side (heights +0..12), \
         densities cycled, margins 0 / 1 / 2 / 3.5 cells; endpoints: two random free cells, \
         two random points strictly inside free cells, start = goal, a \
         convex corner as the start, or a goal walled in by a closed ring of obstacle cells \
         beyond the margin (unreachable unless the start is inside); masks for the learned planners: empty, everything, 10 % \
         random cells, or a band along the start–goal line. Invariants and the independent \
         grid search: `crates/cnrrt-bench/src/stress.rs`. A smaller slice runs in CI \
         (`crates/cnrrt-bench/tests/stress.rs`). Every planner runs under the paper profile \
         (with the iteration budget above), and every sampling planner again under the \
         practical profile (its own budgets, docs/decisions.md).\n\n",
    );
    md.push_str("| density | margin | problems | solvable (grid search) |");
    for (k, profile) in &planners {
        md.push_str(&format!(" {k} ({profile}) |"));
    }
    md.push_str("\n|---|---|---|---|");
    md.push_str(&"---|".repeat(planners.len()));
    md.push('\n');
    for density in DENSITIES {
        for margin in &options.margins {
            let rows: Vec<&StressOutcome> = outcomes
                .iter()
                .filter(|o| o.density == density && o.margin == *margin)
                .collect();
            let solvable = rows.iter().filter(|o| o.solvable).count();
            md.push_str(&format!(
                "| {} | {margin} | {} | {solvable} |",
                density_name(density),
                rows.len()
            ));
            for &k in &planners {
                let n = rows
                    .iter()
                    .filter(|o| o.solved.iter().any(|&(p, ok)| p == k && ok))
                    .count();
                md.push_str(&format!(" {n} |"));
            }
            md.push('\n');
        }
    }
    md.push_str("\nPlanner columns: problems on which the planner returned a (checked) path.\n\n");
    let solvable_total = outcomes.iter().filter(|o| o.solvable).count();
    md.push_str("| planner (profile) | solved / solvable | share |\n|---|---|---|\n");
    for &k in &planners {
        let n = outcomes
            .iter()
            .filter(|o| o.solvable && o.solved.iter().any(|&(p, ok)| p == k && ok))
            .count();
        md.push_str(&format!(
            "| {} ({}) | {n} / {solvable_total} | {:.2}% |\n",
            k.0,
            k.1,
            100.0 * n as f64 / solvable_total.max(1) as f64
        ));
    }
    md.push('\n');
    md.push_str("| endpoints | problems | solvable |\n|---|---|---|\n");
    for kind in cnrrt_bench::stress::ENDPOINTS {
        let rows: Vec<&StressOutcome> = outcomes.iter().filter(|o| o.endpoints == kind).collect();
        let solvable = rows.iter().filter(|o| o.solvable).count();
        md.push_str(&format!("| {kind} | {} | {solvable} |\n", rows.len()));
    }
    if !violations.is_empty() {
        md.push_str("\n## Broken invariants (first 50)\n\n");
        let listed = outcomes
            .iter()
            .flat_map(|o| o.violations.iter().map(move |v| (o.index, v)));
        for (index, v) in listed.take(50) {
            md.push_str(&format!("- problem {index}: {v}\n"));
        }
    }
    std::fs::create_dir_all(&out)?;
    std::fs::write(out.join("stress.md"), md)?;
    println!(
        "{} problems, {} broken invariants, {:.0} s; wrote {}",
        outcomes.len(),
        violations.len(),
        wall.as_secs_f64(),
        out.join("stress.md").display()
    );
    if violations.is_empty() {
        Ok(())
    } else {
        Err(format!("{} broken invariants; see stress.md", violations.len()).into())
    }
}

fn quality(
    seeds: u64,
    model: Option<PathBuf>,
    out: PathBuf,
    corner_radius: f64,
    shortcut: bool,
    sampler: cnrrt::SamplerOptions,
) -> Result<(), Box<dyn std::error::Error>> {
    let problems = fixture_problems(cnrrt_bench::fixtures_dir())?;
    let predictor = cnrrt::load_predictor(model.as_deref())?;
    let protocol = Protocol {
        seeds,
        guided: cnrrt::GuidedOptions {
            corner_radius,
            sampler,
            ..cnrrt::GuidedOptions::default()
        },
        shortcut,
        ..Protocol::default()
    };
    let total = problems.len() * (4 * seeds as usize + 1);
    let bar = progress_bar(total);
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
        cnrrt_bench::config_text(&RrtStarConfig {
            shortcut,
            ..PlannerKind::RrtStar.paper_config()
        }),
        cnrrt_bench::config_text(&RrtStarConfig {
            shortcut,
            ..PlannerKind::ConvexNeuralRrtStar.paper_config()
        }),
        cnrrt_bench::guided_text(&protocol.guided),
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
    std::fs::create_dir_all(&out)?;
    std::fs::write(out.join("neural-quality.md"), &md)?;
    let json = serde_json::json!({
        "provenance": provenance(),
        "model": predictor.name(),
        "seeds": seeds,
        "by_difficulty": json_rows,
        "runs": runs,
    });
    std::fs::write(
        out.join("neural-quality.json"),
        serde_json::to_string_pretty(&json)?,
    )?;
    print!("{md}");
    Ok(())
}

fn fmt_stat(s: Option<Stat>, scale: f64, digits: usize) -> String {
    s.map_or("–".into(), |v| {
        format!(
            "{:.*} ± {:.*}",
            digits,
            v.mean * scale,
            digits,
            v.std * scale
        )
    })
}

fn paper(
    seeds: u64,
    model: Option<PathBuf>,
    out: PathBuf,
) -> Result<(), Box<dyn std::error::Error>> {
    let problems = fixture_problems(cnrrt_bench::fixtures_dir())?;
    let predictor = cnrrt::load_predictor(model.as_deref())?;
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
            let extra = (k == PlannerKind::NeuralInformedRrtStar)
                .then_some((k, cnrrt_bench::NO_NEURAL_CONNECT));
            std::iter::once((k, "")).chain(extra)
        })
        .collect();
    let bar = progress_bar(total);
    let runs = run(&problems, &protocol, Some(&predictor), |d| {
        bar.set_position(d as u64)
    })?;
    bar.finish_and_clear();

    let mut md = String::new();
    writeln!(
        md,
        "# The paper's protocol on the fixture maps (Tables 1–3)\n"
    )?;
    writeln!(
        md,
        "Regenerate: `cargo run --release -p cnrrt-bench -- paper --seeds {seeds}` (writes paper-tables.md, .csv and .json here).\n"
    )?;
    writeln!(md, "Machine: {}.  ", provenance())?;
    writeln!(
        md,
        "Parameters: RRT*, Neural and Neural Informed RRT*: {}; Convex-Neural RRT*: {}; {}; margin 2; {seeds} seeds; LTA* once (deterministic). Time is the whole query; planning is time without the inference, inference the model's part (the paper's times exclude inference: compare its times with the planning column). Mean ± std; length and smoothness over successful runs.\n",
        cnrrt_bench::config_text(&PlannerKind::RrtStar.paper_config()),
        cnrrt_bench::config_text(&PlannerKind::ConvexNeuralRrtStar.paper_config()),
        cnrrt_bench::guided_text(&protocol.guided),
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
            let s = cnrrt_bench::summarise_variant(&runs, kind, variant, keep);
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
    std::fs::create_dir_all(&out)?;
    std::fs::write(out.join("paper-tables.md"), &md)?;
    std::fs::write(out.join("paper-tables.csv"), &csv)?;
    let json = serde_json::json!({ "provenance": provenance(), "seeds": seeds, "model": predictor.name(), "runs": runs });
    std::fs::write(
        out.join("paper-tables.json"),
        serde_json::to_string_pretty(&json)?,
    )?;
    print!("{md}");
    Ok(())
}

const COLORS: [&str; 5] = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#555555"];

fn convergence(
    seeds: u64,
    iterations: usize,
    model: Option<PathBuf>,
    out: PathBuf,
) -> Result<(), Box<dyn std::error::Error>> {
    use cnrrt_bench::plot::{Series, line_chart};
    let problems = fixture_problems(cnrrt_bench::fixtures_dir())?;
    let predictor = cnrrt::load_predictor(model.as_deref())?;
    let planners = SAMPLING_PLANNERS;
    let optimum: Vec<f64> = problems
        .iter()
        .map(|p| {
            cnrrt::plan(
                PlannerKind::LtaStar,
                &p.query,
                None,
                &PlannerKind::LtaStar.paper_config(),
                0,
            )
            .map(|s| s.length)
        })
        .collect::<Result<_, _>>()?;
    let bar = progress_bar(problems.len() * planners.len() * seeds as usize);
    // curves[difficulty][planner][iteration] = (sum of cost / optimum, runs solved)
    let mut curves = vec![vec![vec![(0.0f64, 0usize); iterations]; planners.len()]; 3];
    let mut runs_per = [0usize; 3];
    let mut done = 0;
    for (pi, p) in problems.iter().enumerate() {
        let d = DENSITIES.iter().position(|&d| d == p.density).unwrap_or(0);
        runs_per[d] += seeds as usize;
        let prediction = cnrrt::predict_regions(&predictor, &p.query)?;
        let guided = cnrrt::GuidedOptions::default();
        for (k, &kind) in planners.iter().enumerate() {
            let mut config = kind.paper_config();
            config.max_iterations = iterations;
            config.early_stop = None;
            // Neural Informed RRT* plans with the region Neural Connect joins.
            let regions =
                cnrrt::connect_for(kind, &predictor, &p.query, prediction.clone(), &guided)?;
            for seed in 0..seeds {
                let s =
                    cnrrt::plan_with_prediction(kind, &p.query, &regions, &guided, &config, seed)?;
                for (i, slot) in curves[d][k].iter_mut().enumerate() {
                    let c = s
                        .cost_trace
                        .get(i)
                        .or(s.cost_trace.last())
                        .copied()
                        .unwrap_or(f64::INFINITY);
                    if c.is_finite() {
                        slot.0 += c / optimum[pi];
                        slot.1 += 1;
                    }
                }
                done += 1;
                bar.set_position(done);
            }
        }
    }
    bar.finish_and_clear();
    let mut md = String::new();
    writeln!(md, "# Convergence (paper §4.4)\n")?;
    writeln!(
        md,
        "Regenerate: `cargo run --release -p cnrrt-bench -- convergence --seeds {seeds} --iterations {iterations}`.\n"
    )?;
    writeln!(md, "Machine: {}.  ", provenance())?;
    writeln!(
        md,
        "Best path cost divided by the LTA* optimum, averaged at each iteration over the runs that have a path by then (18 fixture maps, {seeds} seeds per planner and map, paper parameters, Convex-Neural RRT*'s early stop off so every curve runs {iterations} iterations). The share of runs with a path is in the table; the dashed line is the optimum.\n"
    )?;
    writeln!(
        md,
        "| difficulty | planner | solved at 100 it | solved at {iterations} it | cost/optimum at 100 | at 500 | at {iterations} |"
    )?;
    writeln!(md, "|---|---|---|---|---|---|---|")?;
    for (d, density) in DENSITIES.iter().enumerate() {
        let mut series = Vec::new();
        for (k, &kind) in planners.iter().enumerate() {
            let c = &curves[d][k];
            let points: Vec<(f64, f64)> = c
                .iter()
                .enumerate()
                .map(|(i, &(sum, n))| {
                    (
                        (i + 1) as f64,
                        if n * 2 >= runs_per[d] {
                            sum / n as f64
                        } else {
                            f64::NAN
                        },
                    )
                })
                .collect();
            let at = |i: usize| {
                c.get(i.min(iterations) - 1)
                    .map_or("–".to_string(), |&(sum, n)| {
                        if n > 0 {
                            format!("{:.3}", sum / n as f64)
                        } else {
                            "–".into()
                        }
                    })
            };
            let solved = |i: usize| {
                c.get(i.min(iterations) - 1)
                    .map_or("–".to_string(), |&(_, n)| {
                        format!("{:.0}%", 100.0 * n as f64 / runs_per[d].max(1) as f64)
                    })
            };
            writeln!(
                md,
                "| {} | {} | {} | {} | {} | {} | {} |",
                density_name(*density),
                kind.name(),
                solved(100),
                solved(iterations),
                at(100),
                at(500),
                at(iterations)
            )?;
            series.push(Series {
                label: kind.name().into(),
                points,
                color: COLORS[k],
                dashed: false,
            });
        }
        series.push(Series {
            label: "LTA* optimum".into(),
            points: vec![(1.0, 1.0), (iterations as f64, 1.0)],
            color: COLORS[4],
            dashed: true,
        });
        let svg = line_chart(
            &format!("Convergence on {} maps", density_name(*density)),
            "iteration",
            "best cost / LTA* optimum",
            &series,
        );
        std::fs::create_dir_all(&out)?;
        let file = format!("convergence-{}.svg", density_name(*density));
        std::fs::write(out.join(&file), &svg)?;
        cnrrt::picture::write_picture(&out.join(file.replace(".svg", ".png")), &svg)?;
    }
    writeln!(
        md,
        "\n![sparse](convergence-sparse.png) ![medium](convergence-medium.png) ![hard](convergence-hard.png)"
    )?;
    std::fs::write(out.join("convergence.md"), &md)?;
    print!("{md}");
    Ok(())
}

fn noise(
    seeds: u64,
    profile: cnrrt::Profile,
    model: Option<PathBuf>,
    out: PathBuf,
) -> Result<(), Box<dyn std::error::Error>> {
    use cnrrt::Noise;
    let problems = fixture_problems(cnrrt_bench::fixtures_dir())?;
    let predictor = cnrrt::load_predictor(model.as_deref())?;
    let settings = [
        ("clean", Noise::None),
        ("shift σ = 2", Noise::Shift { sigma: 2.0 }),
        ("shift σ = 4", Noise::Shift { sigma: 4.0 }),
        ("delete 30%", Noise::Delete { fraction: 0.3 }),
        ("delete 60%", Noise::Delete { fraction: 0.6 }),
    ];
    let bar = progress_bar(problems.len() * settings.len() * seeds as usize);
    let mut all: Vec<(usize, Run)> = Vec::new();
    for (i, (_, n)) in settings.iter().enumerate() {
        let protocol = Protocol {
            planners: vec![PlannerKind::ConvexNeuralRrtStar],
            seeds,
            guided: cnrrt::GuidedOptions {
                noise: *n,
                ..cnrrt::GuidedOptions::default()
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
    let mut md = String::new();
    writeln!(md, "# Robustness to prediction noise (paper §4.5)\n")?;
    writeln!(
        md,
        "Regenerate: `cargo run --release -p cnrrt-bench -- noise --seeds {seeds}{}`. Profile: {profile}.\n",
        if profile == cnrrt::Profile::Paper {
            String::new()
        } else {
            format!(" --profile {profile} --out {}", out.display())
        }
    )?;
    writeln!(md, "Machine: {}.  ", provenance())?;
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
    std::fs::create_dir_all(&out)?;
    std::fs::write(out.join("noise.md"), &md)?;
    std::fs::write(
        out.join("noise.json"),
        serde_json::to_string_pretty(
            &serde_json::json!({ "provenance": provenance(), "seeds": seeds, "rows": json }),
        )?,
    )?;
    print!("{md}");
    Ok(())
}

fn sensitivity(
    maps: u64,
    runs: u64,
    model: Option<PathBuf>,
    out: PathBuf,
) -> Result<(), Box<dyn std::error::Error>> {
    use cnrrt::corners::generate::{GeneratorOptions, generate_map, sample_pairs};
    use cnrrt_bench::plot::heatmap;
    let predictor = cnrrt::load_predictor(model.as_deref())?;
    let alpha_pred = [0.0, 0.1, 0.3, 0.5, 0.7, 0.9]; // 0: no preference for predicted corners (§4.3)
    let alpha_explore = [0.0, 0.1, 0.2, 0.3, 0.4];
    let options = GeneratorOptions::default();
    let kind = PlannerKind::ConvexNeuralRrtStar;
    // (difficulty, query, LTA* length, prediction) for `maps` generated maps per difficulty;
    // seeds 50 000 + … are clear of the benchmark (101–306) and training (10 000 + i) maps.
    let mut problems = Vec::new();
    for (d, density) in DENSITIES.iter().enumerate() {
        for m in 0..maps {
            let seed = 50_000 + 1000 * d as u64 + m;
            let map = generate_map(*density, seed, &options)?;
            let mut rng = cnrrt::core::SeededRng::new(seed);
            let Some((start, goal)) = sample_pairs(&map.planning, 1, &options, &mut rng)
                .into_iter()
                .next()
            else {
                continue;
            };
            let query = cnrrt::Query::new(map.raw.clone(), options.margin, start, goal)?;
            let opt = cnrrt::plan(
                PlannerKind::LtaStar,
                &query,
                None,
                &PlannerKind::LtaStar.paper_config(),
                0,
            )?
            .length;
            let prediction = cnrrt::predict_regions(&predictor, &query)?;
            problems.push((d, query, opt, prediction));
        }
    }
    let bar = progress_bar(problems.len() * alpha_pred.len() * alpha_explore.len() * runs as usize);
    // cells[d][row = alpha_pred][col = alpha_explore] = (excess, time, smooth, successes, runs)
    let mut cells =
        vec![
            vec![
                vec![(Vec::new(), Vec::new(), Vec::new(), 0usize, 0usize); alpha_explore.len()];
                alpha_pred.len()
            ];
            3
        ];
    let mut done = 0;
    for (d, query, opt, prediction) in &problems {
        for (r, &ap) in alpha_pred.iter().enumerate() {
            for (c, &ae) in alpha_explore.iter().enumerate() {
                let guided = cnrrt::GuidedOptions {
                    sampler: cnrrt::SamplerOptions {
                        alpha_explore: ae,
                        alpha_pred: ap,
                        ..cnrrt::SamplerOptions::default()
                    },
                    ..cnrrt::GuidedOptions::default()
                };
                for seed in 0..runs {
                    let s = cnrrt::plan_with_prediction(
                        kind,
                        query,
                        prediction,
                        &guided,
                        &kind.paper_config(),
                        seed,
                    )?;
                    let cell = &mut cells[*d][r][c];
                    cell.4 += 1;
                    // Planning time only: the prediction is made once per map and is the
                    // same for every setting.
                    cell.1
                        .push((s.elapsed - s.inference.unwrap_or_default()).as_secs_f64() * 1e3);
                    if s.is_success() {
                        cell.0.push(100.0 * (s.length / opt - 1.0));
                        cell.2.push(s.smoothness);
                        cell.3 += 1;
                    }
                    done += 1;
                    bar.set_position(done);
                }
            }
        }
    }
    bar.finish_and_clear();
    std::fs::create_dir_all(&out)?;
    let mut md = String::new();
    writeln!(md, "# Sensitivity to α_pred and α_explore (paper §4.3)\n")?;
    writeln!(
        md,
        "Regenerate: `cargo run --release -p cnrrt-bench -- sensitivity --maps {maps} --runs {runs}`.\n"
    )?;
    writeln!(md, "Machine: {}.  ", provenance())?;
    writeln!(
        md,
        "Convex-Neural RRT* on {maps} generated maps per difficulty (generator seeds 50 000 + 1000·d + m, one start–goal pair each), {runs} runs per setting and map, paper parameters otherwise. Rows α_pred, columns α_explore. Length as excess over the LTA* optimum (%), time = planning time (the one inference per map excluded), smoothness in radians, success in %.\n"
    )?;
    let metrics: [(&str, &str); 4] = [
        ("length", "length excess over LTA* (%)"),
        ("time", "planning time (ms)"),
        ("smoothness", "smoothness (rad)"),
        ("success", "success (%)"),
    ];
    for (d, density) in DENSITIES.iter().enumerate() {
        writeln!(md, "## {}\n", density_name(*density))?;
        for (mi, (key, label)) in metrics.iter().enumerate() {
            let values: Vec<Vec<Option<f64>>> = cells[d]
                .iter()
                .map(|row| {
                    row.iter()
                        .map(|cell| match mi {
                            0 => Stat::of(cell.0.iter().copied()).map(|s| s.mean),
                            1 => Stat::of(cell.1.iter().copied()).map(|s| s.mean),
                            2 => Stat::of(cell.2.iter().copied()).map(|s| s.mean),
                            _ => (cell.4 > 0).then(|| 100.0 * cell.3 as f64 / cell.4 as f64),
                        })
                        .collect()
                })
                .collect();
            writeln!(md, "**{label}**\n")?;
            write!(md, "| α_pred \\ α_explore |")?;
            for ae in alpha_explore {
                write!(md, " {ae} |")?;
            }
            writeln!(md)?;
            writeln!(md, "|---|{}", "---|".repeat(alpha_explore.len()))?;
            for (r, ap) in alpha_pred.iter().enumerate() {
                write!(md, "| {ap} |")?;
                for v in &values[r] {
                    write!(md, " {} |", v.map_or("–".into(), |v| format!("{v:.2}")))?;
                }
                writeln!(md)?;
            }
            writeln!(md)?;
            let svg = heatmap(
                &format!("{label}, {} maps", density_name(*density)),
                "α_explore",
                "α_pred",
                &alpha_explore,
                &alpha_pred,
                &values,
                |v| format!("{v:.2}"),
            );
            let file = format!("sensitivity-{key}-{}.svg", density_name(*density));
            std::fs::write(out.join(&file), &svg)?;
        }
    }
    std::fs::write(out.join("sensitivity.md"), &md)?;
    print!("{md}");
    Ok(())
}

fn scaling(
    data: PathBuf,
    queries: usize,
    seeds: u64,
    model: Option<PathBuf>,
    out: PathBuf,
) -> Result<(), Box<dyn std::error::Error>> {
    use cnrrt::grid::io;
    use cnrrt_bench::plot::{Series, line_chart};
    let predictor = cnrrt::load_predictor(model.as_deref())?;
    let planners = PAPER_PLANNERS;
    let sizes = [256usize, 512, 1024];
    let mut md = String::new();
    writeln!(
        md,
        "# Scaling to larger maps (Moving AI Berlin_0 at 256, 512, 1024)\n"
    )?;
    writeln!(
        md,
        "Regenerate: `cargo run --release -p cnrrt-bench -- scaling --queries {queries} --seeds {seeds}` (maps from `{}`).\n",
        data.display()
    )?;
    writeln!(md, "Machine: {}.  ", provenance())?;
    writeln!(
        md,
        "Margin 0 (the maps are already the planning grids), paper parameters ({}): the step and radius are in cells, so the larger maps need more of them and RRT* variants with a fixed budget fail more often. The 224×224 model sees each map downscaled by max(w, h)/224 (docs/decisions.md) and its prediction is brought back by nearest neighbour. {queries} queries per map from the longest .scen buckets, {seeds} seeds each (LTA* once). Time includes corner extraction and inference.\n",
        cnrrt_bench::config_text(&PlannerKind::RrtStar.paper_config())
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
        let mut qs = Vec::new();
        for e in picks {
            let start = cnrrt::core::Point::new(e.start.0 as f64, e.start.1 as f64);
            let goal = cnrrt::core::Point::new(e.goal.0 as f64, e.goal.1 as f64);
            if let Ok(q) = cnrrt::Query::new(raw.clone(), 0.0, start, goal) {
                qs.push(q);
            }
        }
        let optimum: Vec<f64> = qs
            .iter()
            .map(|q| {
                cnrrt::plan(
                    PlannerKind::LtaStar,
                    q,
                    None,
                    &PlannerKind::LtaStar.paper_config(),
                    0,
                )
                .map(|s| s.length)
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
                    let s = cnrrt::plan_guided(
                        kind,
                        q,
                        &predictor,
                        &cnrrt::GuidedOptions::default(),
                        &kind.paper_config(),
                        seed,
                    )?;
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
    std::fs::create_dir_all(&out)?;
    std::fs::write(out.join("scaling-time.svg"), &svg)?;
    cnrrt::picture::write_picture(&out.join("scaling-time.png"), &svg)?;
    writeln!(md, "\n![time against size](scaling-time.png)")?;
    std::fs::write(out.join("scaling.md"), &md)?;
    print!("{md}");
    Ok(())
}

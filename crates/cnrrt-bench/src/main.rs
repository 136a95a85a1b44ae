//! `cnrrt-bench`: the experiments, written as tables under `docs/results/`.
//!
//! This file is the command line and its dispatch; each subcommand is one module of
//! [`cnrrt_bench::experiments`] (`cnrrt-bench quality`, for one: the learned planners on the
//! 18 fixture problems against the LTA* optimum, docs/results/neural-quality.md).
use clap::{Parser, Subcommand};
use cnrrt_bench::experiments::{self, Failure};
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
    /// Many queries on one prepared map against the one-shot path (a map prepared per
    /// query), per planner, on a hard fixture map and the 1024² street map (many-queries.md).
    ManyQueries {
        /// Queries per map.
        #[arg(long, default_value_t = 1000)]
        queries: usize,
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
    Reliability(experiments::reliability::ReliabilityArgs),
    /// Guidance models compared: speed, waypoint recall, Convex-Neural RRT* with each and with
    /// the label, and the frame policies on the street maps (guidance.md and guidance.json).
    Guidance(experiments::guidance::GuidanceArgs),
    /// The model's paper-profile gap to the LTA* label on a larger held-out sample of every
    /// density and family, drawn from fresh seeds (gap.md and gap.json).
    Gap(experiments::gap::GapArgs),
    /// Frame policies for maps larger than 224 on the tuning, evaluation or a held-out set of
    /// large maps (frames-{sets}.md and .json; frames-held-out-{seed} for another first seed).
    Frames(experiments::frames::FramesArgs),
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

fn execute(cli: Cli) -> Result<(), Failure> {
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
            experiments::quality::quality(
                seeds,
                model.as_deref(),
                &out,
                corner_radius,
                shortcut,
                sampler,
            )
        }
        Command::Paper { seeds, model, out } => {
            experiments::paper::paper(seeds, model.as_deref(), &out)
        }
        Command::Convergence {
            seeds,
            iterations,
            model,
            out,
        } => experiments::convergence::convergence(seeds, iterations, model.as_deref(), &out),
        Command::Noise {
            seeds,
            profile,
            model,
            out,
        } => experiments::noise::noise(seeds, profile, model.as_deref(), &out),
        Command::Sensitivity {
            maps,
            runs,
            model,
            out,
        } => experiments::sensitivity::sensitivity(maps, runs, model.as_deref(), &out),
        Command::ManyQueries {
            queries,
            model,
            out,
        } => experiments::many_queries::many_queries(
            &cnrrt_bench::reliability::fixtures_root(),
            queries,
            model.as_deref(),
            &out,
        ),
        Command::Scaling {
            data,
            queries,
            seeds,
            model,
            out,
        } => experiments::scaling::scaling(&data, queries, seeds, model.as_deref(), &out),
        Command::Reliability(args) => experiments::reliability::reliability(args),
        Command::Guidance(args) => experiments::guidance::guidance(args),
        Command::Gap(args) => experiments::gap::gap(args),
        Command::Frames(args) => experiments::frames::frames(args),
        Command::FirstInference { model } => {
            let figures = experiments::guidance::first_inference(&model)?;
            println!("{}", serde_json::to_string(&figures)?);
            Ok(())
        }
        Command::Stress {
            problems,
            first_seed,
            iterations,
            out,
        } => experiments::stress::stress(
            cnrrt_bench::stress::StressOptions {
                problems,
                first_seed,
                iterations,
                ..Default::default()
            },
            &out,
        ),
    }
}

//! # cnrrt-bench
//!
//! The experiment harness: runs planners on the fixture problems with the paper's
//! parameters, one timed run at a time, and summarises the runs as mean ± standard deviation
//! per map and per difficulty (the form of the paper's Tables 1–3).
//!
//! ```no_run
//! use cnrrt::PlannerKind;
//! use cnrrt_bench::{Protocol, fixture_problems, run};
//! let problems = fixture_problems(cnrrt_bench::fixtures_dir())?;
//! let protocol = Protocol { planners: vec![PlannerKind::LtaStar], seeds: 1, ..Protocol::default() };
//! let runs = run(&problems, &protocol, None, |_| {})?;
//! assert_eq!(runs.len(), 18);
//! # Ok::<(), cnrrt_bench::BenchError>(())
//! ```
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use cnrrt::corners::generate::{Density, Scenario};
use cnrrt::grid::io;
use cnrrt::{PlanError, PlannerKind, Query};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Why an experiment could not run.
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    /// A fixture file could not be read or parsed.
    #[error("cannot read {path}: {reason}")]
    Fixture {
        /// The file.
        path: String,
        /// What went wrong.
        reason: String,
    },
    /// A query could not be planned.
    #[error("{problem}: {source}")]
    Plan {
        /// The problem's map.
        problem: String,
        /// The planner's error.
        source: PlanError,
    },
}

/// The committed benchmark maps (`fixtures/maps` of the checkout this crate was built from).
pub fn fixtures_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/maps")
}

/// One benchmark problem: a map, its density and the query on it.
#[derive(Clone, Debug)]
pub struct BenchProblem {
    /// The map file relative to the fixtures folder (`hard/map1.png`).
    pub name: String,
    /// Sparse, medium or hard.
    pub density: Density,
    /// The inflated map, start and goal.
    pub query: Query,
}

/// Loads the problems listed in `dir/scenarios.json`.
pub fn fixture_problems(dir: impl AsRef<Path>) -> Result<Vec<BenchProblem>, BenchError> {
    let dir = dir.as_ref();
    let file = dir.join("scenarios.json");
    let fail = |reason: String| BenchError::Fixture {
        path: file.display().to_string(),
        reason,
    };
    let text = std::fs::read_to_string(&file).map_err(|e| fail(e.to_string()))?;
    let scenarios: Vec<Scenario> = serde_json::from_str(&text).map_err(|e| fail(e.to_string()))?;
    scenarios
        .into_iter()
        .map(|s| {
            let raw = io::load_map(dir.join(&s.map)).map_err(|e| BenchError::Fixture {
                path: s.map.clone(),
                reason: e.to_string(),
            })?;
            let start = cnrrt::core::Point::new(s.start[0], s.start[1]);
            let goal = cnrrt::core::Point::new(s.goal[0], s.goal[1]);
            let query =
                Query::new(raw, s.margin, start, goal).map_err(|source| BenchError::Plan {
                    problem: s.map.clone(),
                    source,
                })?;
            Ok(BenchProblem {
                name: s.map,
                density: s.density,
                query,
            })
        })
        .collect()
}

/// The paper's five planners in its table order.
pub const PAPER_PLANNERS: [PlannerKind; 5] = [
    PlannerKind::RrtStar,
    PlannerKind::NeuralRrtStar,
    PlannerKind::NeuralInformedRrtStar,
    PlannerKind::ConvexNeuralRrtStar,
    PlannerKind::LtaStar,
];

/// The four sampling planners of [`PAPER_PLANNERS`] (all but LTA*).
pub const SAMPLING_PLANNERS: [PlannerKind; 4] = [
    PlannerKind::RrtStar,
    PlannerKind::NeuralRrtStar,
    PlannerKind::NeuralInformedRrtStar,
    PlannerKind::ConvexNeuralRrtStar,
];

/// What to run.
#[derive(Clone, Debug)]
pub struct Protocol {
    /// Planners, in table order.
    pub planners: Vec<PlannerKind>,
    /// Runs per planner and problem, seeds `0..seeds` (the paper: 10).
    pub seeds: u64,
    /// Options for the learned planners (threshold, noise).
    pub guided: cnrrt::GuidedOptions,
    /// Keep each run's best cost per iteration (for convergence curves).
    pub keep_traces: bool,
    /// Shortcut the RRT* variants' paths after planning (off in the paper).
    pub shortcut: bool,
    /// The RRT* settings: the paper's fixed ones, or the practical profile's per problem
    /// (its sampling options are then merged into `guided`, keeping `guided`'s noise).
    pub profile: cnrrt::Profile,
    /// Also run Neural Informed RRT* without Neural Connect (variant `no Neural Connect`).
    pub both_neural_connect: bool,
}

impl Default for Protocol {
    /// The paper's five planners (RRT*, Neural RRT*, Neural Informed RRT*, Convex-Neural
    /// RRT*, LTA*), 10 seeds each.
    fn default() -> Self {
        Self {
            planners: PAPER_PLANNERS.to_vec(),
            seeds: 10,
            guided: cnrrt::GuidedOptions::default(),
            keep_traces: false,
            shortcut: false,
            profile: cnrrt::Profile::Paper,
            both_neural_connect: false,
        }
    }
}

/// One planner run on one problem.
#[derive(Clone, Debug, Serialize)]
pub struct Run {
    /// The problem's map.
    pub map: String,
    /// Its density.
    pub density: Density,
    /// The planner (serialised by its name, docs/conventions.md "The command-line contract").
    #[serde(serialize_with = "planner_name")]
    pub planner: PlannerKind,
    /// A variant of the planner (empty for the planner as configured; `no Neural Connect` for
    /// Neural Informed RRT* sampling its first prediction, with [`Protocol::both_neural_connect`]).
    #[serde(skip_serializing_if = "String::is_empty")]
    pub variant: String,
    /// The seed.
    pub seed: u64,
    /// Whether a path was found.
    pub success: bool,
    /// Path length in cells (None on failure).
    pub length: Option<f64>,
    /// Path smoothness in radians (None on failure).
    pub smoothness: Option<f64>,
    /// Wall-clock seconds of the query, inference included.
    pub time_s: f64,
    /// Seconds of model inference, for the learned planners.
    pub inference_s: Option<f64>,
    /// Iterations (nodes expanded for LTA*).
    pub iterations: usize,
    /// Best cost after each iteration, when the protocol keeps traces.
    #[serde(skip)]
    pub cost_trace: Vec<f64>,
}

fn planner_name<S: serde::Serializer>(k: &PlannerKind, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(k.name())
}

/// Runs every planner of `protocol` on every problem with every seed, one at a time (so the
/// timings do not compete), calling `progress(done)` after each run. The learned planners
/// need `predictor`; without one they are skipped.
pub fn run(
    problems: &[BenchProblem],
    protocol: &Protocol,
    predictor: Option<&cnrrt::Predictor>,
    mut progress: impl FnMut(usize),
) -> Result<Vec<Run>, BenchError> {
    let mut runs = Vec::new();
    for problem in problems {
        for &kind in &protocol.planners {
            if kind.needs_prediction() && predictor.is_none() {
                continue;
            }
            let mut config = protocol.profile.config(kind, &problem.query.problem);
            config.shortcut |= protocol.shortcut;
            let guided = match protocol.profile {
                cnrrt::Profile::Paper => protocol.guided,
                cnrrt::Profile::Practical => cnrrt::GuidedOptions {
                    sampler: cnrrt::Profile::Practical.sampler_options(),
                    ..protocol.guided
                },
            };
            // LTA* is deterministic: one run stands for every seed.
            let seeds = if kind == PlannerKind::LtaStar {
                1
            } else {
                protocol.seeds
            };
            let mut variants = vec![(String::new(), guided)];
            if protocol.both_neural_connect
                && kind == PlannerKind::NeuralInformedRrtStar
                && guided.neural_connect.is_some()
            {
                let without = cnrrt::GuidedOptions {
                    neural_connect: None,
                    ..guided
                };
                variants.push((NO_NEURAL_CONNECT.to_string(), without));
            }
            for (variant, guided) in variants {
                for seed in 0..seeds {
                    let failed = |source| BenchError::Plan {
                        problem: problem.name.clone(),
                        source,
                    };
                    let s = match predictor {
                        Some(p) => {
                            cnrrt::plan_guided(kind, &problem.query, p, &guided, &config, seed)
                        }
                        None => cnrrt::plan(kind, &problem.query, None, &config, seed),
                    }
                    .map_err(failed)?;
                    let finite = |v: f64| v.is_finite().then_some(v);
                    runs.push(Run {
                        map: problem.name.clone(),
                        density: problem.density,
                        planner: kind,
                        variant: variant.clone(),
                        seed,
                        success: s.is_success(),
                        length: finite(s.length),
                        smoothness: finite(s.smoothness),
                        time_s: s.elapsed.as_secs_f64(),
                        inference_s: s.inference.map(|d| d.as_secs_f64()),
                        iterations: s.iterations,
                        cost_trace: if protocol.keep_traces {
                            s.cost_trace
                        } else {
                            Vec::new()
                        },
                    });
                    progress(runs.len());
                }
            }
        }
    }
    Ok(runs)
}

/// The [`Run::variant`] of Neural Informed RRT* without Neural Connect.
pub const NO_NEURAL_CONNECT: &str = "no Neural Connect";

/// Mean and sample standard deviation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Stat {
    /// Arithmetic mean.
    pub mean: f64,
    /// Sample standard deviation (0 for one value).
    pub std: f64,
    /// Number of values.
    pub n: usize,
}

impl Stat {
    /// The statistics of `values`; `None` when empty.
    ///
    /// ```
    /// let s = cnrrt_bench::Stat::of([1.0, 2.0, 3.0]).unwrap();
    /// assert_eq!((s.mean, s.std, s.n), (2.0, 1.0, 3));
    /// ```
    pub fn of(values: impl IntoIterator<Item = f64>) -> Option<Self> {
        let v: Vec<f64> = values.into_iter().collect();
        if v.is_empty() {
            return None;
        }
        let n = v.len() as f64;
        let mean = v.iter().sum::<f64>() / n;
        let var = if v.len() > 1 {
            v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)
        } else {
            0.0
        };
        Some(Self {
            mean,
            std: var.sqrt(),
            n: v.len(),
        })
    }

    /// `mean ± std` with `digits` decimals.
    pub fn show(&self, digits: usize) -> String {
        format!("{:.*} ± {:.*}", digits, self.mean, digits, self.std)
    }
}

/// The summary of one planner over a set of runs.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    /// The planner's name (docs/conventions.md "The command-line contract").
    pub planner: String,
    /// Runs summarised.
    pub runs: usize,
    /// Share of runs that found a path.
    pub success_rate: f64,
    /// Length over the successful runs.
    pub length: Option<Stat>,
    /// Smoothness over the successful runs.
    pub smoothness: Option<Stat>,
    /// Time over all runs (inference included).
    pub time_s: Option<Stat>,
    /// Planning time over all runs: the time without the inference.
    pub planning_s: Option<Stat>,
    /// Inference time over the runs that ran the model.
    pub inference_s: Option<Stat>,
}

/// Summarises the runs of `planner` that `keep` selects.
pub fn summarise(runs: &[Run], planner: PlannerKind, keep: impl Fn(&Run) -> bool) -> Summary {
    summarise_variant(runs, planner, "", keep)
}

/// [`summarise`] for the runs of one [`Run::variant`] of `planner` (`""`: the planner as
/// configured).
pub fn summarise_variant(
    runs: &[Run],
    planner: PlannerKind,
    variant: &str,
    keep: impl Fn(&Run) -> bool,
) -> Summary {
    let mine: Vec<&Run> = runs
        .iter()
        .filter(|r| r.planner == planner && r.variant == variant && keep(r))
        .collect();
    let ok: Vec<&&Run> = mine.iter().filter(|r| r.success).collect();
    Summary {
        planner: if variant.is_empty() {
            planner.name().to_string()
        } else {
            format!("{} ({variant})", planner.name())
        },
        runs: mine.len(),
        success_rate: if mine.is_empty() {
            0.0
        } else {
            ok.len() as f64 / mine.len() as f64
        },
        length: Stat::of(ok.iter().filter_map(|r| r.length)),
        smoothness: Stat::of(ok.iter().filter_map(|r| r.smoothness)),
        time_s: Stat::of(mine.iter().map(|r| r.time_s)),
        planning_s: Stat::of(mine.iter().map(|r| r.time_s - r.inference_s.unwrap_or(0.0))),
        inference_s: Stat::of(mine.iter().filter_map(|r| r.inference_s)),
    }
}

/// The fixtures' densities in table order.
pub const DENSITIES: [Density; 3] = [Density::Sparse, Density::Medium, Density::Hard];

/// The density's name as the tables print it.
pub fn density_name(d: Density) -> &'static str {
    match d {
        Density::Sparse => "sparse",
        Density::Medium => "medium",
        Density::Hard => "hard",
    }
}

/// The machine and commit a table was made on.
pub fn provenance() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|s| s.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let commit = std::process::Command::new("git")
        .args(["rev-parse", "--short", "HEAD"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|| "unknown".into());
    format!("{cpu}, {cores} cores; commit {commit}; release build; runs one at a time")
}

/// A progress bar over `total` runs, drawn on stderr.
pub fn progress_bar(total: usize) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(total as u64);
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{elapsed_precise} [{bar:40}] {pos}/{len} runs ({eta} left)",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

pub mod guidance;
pub mod plot;
pub mod reliability;
pub mod reliability_report;
pub mod stress;

/// RRT* settings as a table prints them, written from the values (never a fixed string).
///
/// ```
/// let c = cnrrt::PlannerKind::ConvexNeuralRrtStar.paper_config();
/// let text = cnrrt_bench::config_text(&c);
/// assert!(text.starts_with("1000 iterations, η = 5, r_near = 7, goal bias 0.05"));
/// assert!(text.contains("early stop when the cost improves by less than 0.01 cells over 100 iterations"));
/// ```
pub fn config_text(c: &cnrrt::core::RrtStarConfig) -> String {
    let mut t = format!(
        "{} iterations, η = {}, r_near = {}, goal bias {}",
        c.max_iterations, c.step, c.radius, c.goal_bias
    );
    if let Some(g) = c.shrinking_radius {
        t += &format!(" (shrinking as {g:.1}·√(ln n / n))");
    }
    if let Some(e) = c.early_stop {
        t += &format!(
            ", early stop when the cost improves by less than {} cells over {} iterations",
            e.epsilon, e.window
        );
    }
    for (on, name) in [
        (c.shortcut, "shortcut"),
        (c.tighten, "tightening"),
        (c.extend_to_reachable, "reachable extension"),
    ] {
        if on {
            t += &format!(", {name}");
        }
    }
    if let Some(limit) = c.time_limit {
        t += &format!(", time limit {limit:?}");
    }
    t
}

/// The learned planners' sampling probabilities, written from the values.
///
/// ```
/// let text = cnrrt_bench::sampler_text(&cnrrt::SamplerOptions::default());
/// assert_eq!(text, "Neural α = 0.5; Convex-Neural α_explore = 0.2, α_pred = 0.5");
/// ```
pub fn sampler_text(s: &cnrrt::SamplerOptions) -> String {
    let mut t = format!(
        "Neural α = {}; Convex-Neural α_explore = {}, α_pred = {}",
        s.neural_alpha, s.alpha_explore, s.alpha_pred
    );
    if s.uniform_share > 0.0 {
        t += &format!(", uniform share {}", s.uniform_share);
    }
    if s.corner_jitter > 0.0 {
        t += &format!(", corner jitter {} cells", s.corner_jitter);
    }
    if let Some(after) = s.rescue_after {
        let region = match s.rescue_region {
            cnrrt::RescueRegion::Uniform => "uniform samples",
            cnrrt::RescueRegion::PathRegion => "Neural RRT*'s sampler on the predicted path region",
        };
        t += &format!(
            ", rescue after {after} iterations without a path ({} of the samples from {region})",
            s.rescue_share
        );
    }
    t
}

/// [`sampler_text`] plus Neural Informed RRT*'s Neural Connect, written from the values.
///
/// ```
/// let text = cnrrt_bench::guided_text(&cnrrt::GuidedOptions::default());
/// assert!(text.ends_with("Neural Informed RRT* with Neural Connect (up to 5 model runs)"));
/// ```
pub fn guided_text(g: &cnrrt::GuidedOptions) -> String {
    let connect = match g.neural_connect {
        Some(c) => format!(
            "Neural Informed RRT* with Neural Connect (up to {} model runs)",
            c.runs
        ),
        None => "Neural Informed RRT* without Neural Connect".to_string(),
    };
    format!("{}; {connect}", sampler_text(&g.sampler))
}

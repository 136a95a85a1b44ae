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

use cnrrt::Query;
use cnrrt::core::Problem;
use cnrrt::grid::generate::{Density, Scenario};
use cnrrt::grid::io;
use cnrrt::grid::scenarios::{ScenarioError, load_scenarios};
use cnrrt::{Guidance, PlanError, PlanOptions, PlannerKind, PreparedMap};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::sync::Arc;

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
    /// A scenario file could not be read or parsed.
    #[error(transparent)]
    Scenarios(#[from] ScenarioError),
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

/// A query posed on a prepared map.
#[derive(Clone, Debug)]
pub struct Posed {
    /// The map, prepared once (shared by the queries on it).
    pub map: Arc<PreparedMap>,
    /// Start and goal.
    pub query: Query,
    /// The query checked on the map.
    pub problem: Problem,
}

impl Posed {
    /// Poses `query` on `map`; `name` names the problem in errors.
    pub fn new(map: Arc<PreparedMap>, query: Query, name: &str) -> Result<Self, BenchError> {
        let problem = map.problem(&query).map_err(|source| BenchError::Plan {
            problem: name.to_string(),
            source,
        })?;
        Ok(Self {
            map,
            query,
            problem,
        })
    }

    /// Prepares `raw` with `margin` and poses `query` on it.
    pub fn prepare(
        raw: cnrrt::grid::OccupancyGrid,
        margin: f64,
        query: Query,
        name: &str,
    ) -> Result<Self, BenchError> {
        let map = PreparedMap::new(raw, margin).map_err(|source| BenchError::Plan {
            problem: name.to_string(),
            source,
        })?;
        Self::new(Arc::new(map), query, name)
    }

    /// The planning grid (the map inflated by the margin).
    pub fn planning(&self) -> &cnrrt::grid::OccupancyGrid {
        self.map.planning()
    }

    /// Plans the query.
    pub fn plan(
        &self,
        kind: PlannerKind,
        guidance: Guidance<'_>,
        options: &PlanOptions,
    ) -> Result<cnrrt::Plan, PlanError> {
        self.map.plan(kind, &self.query, guidance, options)
    }
}

/// One benchmark problem: a map, its density and the query on it.
#[derive(Clone, Debug)]
pub struct BenchProblem {
    /// The map file relative to the fixtures folder (`hard/map1.png`).
    pub name: String,
    /// Sparse, medium or hard.
    pub density: Density,
    /// The query on its prepared map.
    pub posed: Posed,
}

/// Loads the problems listed in `dir/scenarios.json`.
pub fn fixture_problems(dir: impl AsRef<Path>) -> Result<Vec<BenchProblem>, BenchError> {
    let dir = dir.as_ref();
    let scenarios: Vec<Scenario> = load_scenarios(dir.join("scenarios.json"))?;
    scenarios
        .into_iter()
        .map(|s| {
            let raw = io::load_map(dir.join(&s.map)).map_err(|e| BenchError::Fixture {
                path: s.map.clone(),
                reason: e.to_string(),
            })?;
            let posed = Posed::prepare(raw, s.margin, Query::from_xy(s.start, s.goal), &s.map)?;
            Ok(BenchProblem {
                name: s.map,
                density: s.density,
                posed,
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
    /// Options for the learned planners (threshold, noise, sampling probabilities, Neural
    /// Connect); the profile and the seed are the protocol's.
    pub guided: PlanOptions,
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
            guided: PlanOptions::paper(0),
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
            if kind.region().is_some() && predictor.is_none() {
                continue;
            }
            let mut config =
                protocol
                    .profile
                    .config(kind, &problem.posed.problem, problem.posed.planning());
            config.shortcut |= protocol.shortcut;
            let guided = PlanOptions {
                profile: protocol.profile,
                config: Some(config),
                sampler: match protocol.profile {
                    cnrrt::Profile::Paper => protocol.guided.sampler,
                    cnrrt::Profile::Practical => None,
                },
                ..protocol.guided.clone()
            };
            // LTA* is deterministic: one run stands for every seed.
            let seeds = if kind == PlannerKind::LtaStar {
                1
            } else {
                protocol.seeds
            };
            let connects = guided.neural_connect.is_some();
            let mut variants = vec![(String::new(), guided.clone())];
            if protocol.both_neural_connect
                && kind == PlannerKind::NeuralInformedRrtStar
                && connects
            {
                let without = PlanOptions {
                    neural_connect: None,
                    ..guided.clone()
                };
                variants.push((NO_NEURAL_CONNECT.to_string(), without));
            }
            for (variant, guided) in variants {
                for seed in 0..seeds {
                    let guidance = predictor.map_or(Guidance::None, Guidance::Model);
                    let options = PlanOptions {
                        seed,
                        ..guided.clone()
                    };
                    let s = (problem.posed.plan(kind, guidance, &options))
                        .map_err(|source| BenchError::Plan {
                            problem: problem.name.clone(),
                            source,
                        })?
                        .solution;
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
        let (mean, std) = cnrrt::core::mean_std(&v)?;
        Some(Self {
            mean,
            std,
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

pub mod experiments;
pub mod plot;
pub mod reliability;
pub mod report;
pub mod stress;

//! What `cnrrt plan` and `cnrrt batch` share: the planning options, the map prepared once, the
//! guidance (a mask or the model) loaded once, and the JSON object printed per query.
use crate::Failure;
use cnrrt::Query;
use cnrrt::grid::{DEFAULT_MARGIN, Mask};
use cnrrt::{Guidance, Plan, PlanOptions, PlannerKind, Preparation, PreparedMap, Profile};
use cnrrt::{RescueRegion, SamplerOptions};
use std::path::{Path, PathBuf};

/// The options of a plan, common to `plan` and `batch`.
#[derive(clap::Args, Debug)]
pub struct PlanArgs {
    /// Map file to read.
    #[arg(long)]
    pub map: PathBuf,
    /// rrt-star, informed-rrt-star, neural-rrt-star, neural-informed-rrt-star,
    /// convex-neural-rrt-star or lta-star.
    #[arg(long)]
    pub planner: PlannerKind,
    /// Safety margin r_c in cells.
    #[arg(long, default_value_t = DEFAULT_MARGIN, allow_negative_numbers = true)]
    pub margin: f64,
    /// Seed of the random stream: the same seed gives the same path on any machine.
    #[arg(long, default_value_t = 0, allow_negative_numbers = true)]
    pub seed: u64,
    /// Predicted region for the learned planners: a PNG/PGM the size of the map, light
    /// pixels (>= 128) predicted. Without it they run the shipped model.
    #[arg(long)]
    pub mask: Option<PathBuf>,
    /// Guidance model (ONNX) for the learned planners; default: the lookup of
    /// docs/decisions.md ($CNRRT_MODEL, then fixtures/models/guidance.onnx).
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// How the model sees a map larger than 224 cells a side: squash (default: downscaled
    /// to 224), native (the map's own resolution, up to 1024 a side), native:N (up to N), or
    /// auto (squash up to 512 a side, native above; auto:S squashes up to S), or detail
    /// (native where squashing loses detail the query needs: its shortest walks run in a band
    /// of at most 30 cells, as through a maze, or the obstacles average at most 2 squashed
    /// cells across; squash otherwise; detail:N caps the native side at N, detail:N:B:T also
    /// sets the band B in cells and the thickness T in squashed cells, 0 switching a test
    /// off).
    #[arg(long)]
    pub frame: Option<String>,
    /// practical (default: budgets that follow the map, the completeness share, path
    /// smoothing; docs/decisions.md) or paper (the paper's algorithm and numbers exactly).
    #[arg(long, default_value = "practical")]
    pub profile: Profile,
    /// Iterations N_iter (paper: 1000; practical: from the start-goal distance).
    #[arg(long, allow_negative_numbers = true)]
    pub iterations: Option<usize>,
    /// Step eta (paper: 5).
    #[arg(long, allow_negative_numbers = true)]
    pub step: Option<f64>,
    /// Neighbour radius r_near (paper: 7).
    #[arg(long, allow_negative_numbers = true)]
    pub radius: Option<f64>,
    /// Shortcut the path after planning (off in the paper).
    #[arg(long)]
    pub shortcut: bool,
    /// Neural and Neural Informed RRT*: probability of sampling the predicted region
    /// (paper: 0.5).
    #[arg(long, allow_negative_numbers = true)]
    pub neural_alpha: Option<f64>,
    /// Convex-Neural RRT*: probability of a corner outside the hull (paper: 0.2).
    #[arg(long, allow_negative_numbers = true)]
    pub alpha_explore: Option<f64>,
    /// Convex-Neural RRT*: inside the hull, probability of a predicted corner (paper: 0.5).
    #[arg(long, allow_negative_numbers = true)]
    pub alpha_pred: Option<f64>,
    /// Convex-Neural RRT*: mix in rescue samples (see --rescue-region) after this many
    /// iterations without a path (off in the paper; docs/decisions.md).
    #[arg(long)]
    pub rescue_after: Option<usize>,
    /// Convex-Neural RRT*: what the rescue samples, uniform (default) or path-region (the
    /// model's predicted path region, or the --mask given).
    #[arg(long)]
    pub rescue_region: Option<RescueRegion>,
}

impl PlanArgs {
    /// The sampling probabilities: the profile's, with the flags given.
    fn sampler(&self) -> SamplerOptions {
        let defaults = self.profile.sampler_options();
        SamplerOptions {
            neural_alpha: self.neural_alpha.unwrap_or(defaults.neural_alpha),
            alpha_explore: self.alpha_explore.unwrap_or(defaults.alpha_explore),
            alpha_pred: self.alpha_pred.unwrap_or(defaults.alpha_pred),
            rescue_after: self.rescue_after.or(defaults.rescue_after),
            rescue_region: self.rescue_region.unwrap_or(defaults.rescue_region),
            ..defaults
        }
    }
}

/// The guidance of a session, loaded once.
enum Source {
    None,
    Mask(Mask),
    #[cfg(feature = "neural")]
    Model(cnrrt::Predictor),
}

/// A map prepared once and the guidance loaded once, answering queries.
pub struct Session<'a> {
    args: &'a PlanArgs,
    /// The map, prepared.
    pub map: PreparedMap,
    source: Source,
    record_tree: bool,
}

impl<'a> Session<'a> {
    /// Loads and prepares the map: fully for many queries (`batch`), lightly for one
    /// (`plan`, which would not earn back LTA*'s quadratic preparation).
    pub fn prepare(
        args: &'a PlanArgs,
        preparation: Preparation,
        record_tree: bool,
    ) -> Result<Self, Failure> {
        let raw = cnrrt::grid::io::load_map(&args.map)?;
        Ok(Self {
            args,
            map: PreparedMap::with_preparation(raw, args.margin, preparation)?,
            source: Source::None,
            record_tree,
        })
    }

    /// Checks the options, then loads the mask or (for a learned planner without one) the
    /// model. Bad probabilities and frame policies are reported before any file is read or
    /// model run.
    pub fn load_guidance(&mut self) -> Result<(), Failure> {
        let args = self.args;
        self.options(None).validate()?;
        #[cfg(feature = "neural")]
        let frame = args
            .frame
            .as_deref()
            .map(str::parse::<cnrrt::FramePolicy>)
            .transpose()?;
        if let Some(file) = &args.mask {
            self.source = Source::Mask(Mask::load(file)?);
            return Ok(());
        }
        if args.planner.region().is_none() {
            return Ok(());
        }
        #[cfg(feature = "neural")]
        {
            let mut predictor = cnrrt::load_predictor(args.model.as_deref())?;
            if let Some(frame) = frame {
                predictor = predictor.with_frame_policy(frame);
            }
            self.source = Source::Model(predictor);
            Ok(())
        }
        #[cfg(not(feature = "neural"))]
        Err(cnrrt::PlanError::Unavailable(args.planner).into())
    }

    /// The plan options for `query` (`None`: the profile's RRT* settings unchecked against a
    /// query, for validation only).
    fn options(
        &self,
        problem: Option<(&cnrrt::core::Problem, &cnrrt::grid::OccupancyGrid)>,
    ) -> PlanOptions {
        let args = self.args;
        let overrides = cnrrt::ConfigOverrides {
            max_iterations: args.iterations,
            step: args.step,
            radius: args.radius,
            shortcut: args.shortcut,
        };
        // Without overrides the plan derives the profile's settings itself (and searches the
        // practical profile's walk once, not twice).
        let config = problem
            .filter(|_| overrides != cnrrt::ConfigOverrides::default())
            .map(|(problem, grid)| {
                overrides.apply(args.profile.config(args.planner, problem, grid))
            });
        PlanOptions {
            config,
            sampler: Some(args.sampler()),
            record_tree: self.record_tree,
            ..PlanOptions::with_profile(args.profile, args.seed)
        }
    }

    /// Plans one query on the prepared map with the loaded guidance.
    pub fn plan(&self, query: &Query) -> Result<Plan, Failure> {
        let problem = self.map.problem(query)?;
        let guidance = match &self.source {
            Source::None => Guidance::None,
            Source::Mask(mask) => Guidance::Mask(mask),
            #[cfg(feature = "neural")]
            Source::Model(predictor) => Guidance::Model(predictor),
        };
        let options = self.options(Some((&problem, self.map.planning())));
        Ok(self
            .map
            .plan(self.args.planner, query, guidance, &options)?)
    }
}

/// The JSON object of one plan (docs/conventions.md "The command-line contract": the fields
/// of `cnrrt plan --json`).
pub fn plan_json(args: &PlanArgs, map: &Path, plan: &Plan) -> serde_json::Value {
    let s = &plan.solution;
    let finite = |v: f64| v.is_finite().then_some(v);
    let xy = |p: &cnrrt::core::Point| [p.x, p.y];
    serde_json::json!({
        "planner": plan.planner.name(),
        "profile": args.profile.name(),
        "map": map.display().to_string(),
        "margin": args.margin,
        "seed": args.seed,
        "start": xy(&plan.problem.start),
        "goal": xy(&plan.problem.goal),
        "success": s.is_success(),
        "path": s.path.iter().map(xy).collect::<Vec<_>>(),
        "length": finite(s.length),
        "smoothness": finite(s.smoothness),
        "time_s": s.elapsed.as_secs_f64(),
        "iterations": s.iterations,
        "inference_s": s.inference.map(|d| d.as_secs_f64()),
    })
}

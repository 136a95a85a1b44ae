//! The keyword arguments of a plan, mapped to `PlanOptions` exactly as the CLI maps its
//! flags (crates/cnrrt-cli/src/planning.rs), so a Python plan equals `cnrrt plan`'s for the
//! same query, flags and seed.
use crate::convert;
use crate::errors::{OrRaise, plan_error};
use crate::model::{self, ModelArg};
use cnrrt::core::Problem;
use cnrrt::grid::{Mask, OccupancyGrid};
use cnrrt::{
    ConfigOverrides, FramePolicy, PlanOptions, PlannerKind, Profile, RescueRegion, SamplerOptions,
};
use pyo3::prelude::*;

/// What a plan call was asked, checked for names and ranges that need no map.
pub(crate) struct Settings {
    pub planner: PlannerKind,
    pub profile: Profile,
    pub seed: u64,
    overrides: ConfigOverrides,
    sampler: SamplerOptions,
}

/// The keyword arguments as Python passed them.
pub(crate) struct Args<'a, 'py> {
    pub planner: &'a str,
    pub seed: u64,
    pub profile: &'a str,
    pub iterations: Option<i64>,
    pub step: Option<f64>,
    pub radius: Option<f64>,
    pub shortcut: bool,
    pub neural_alpha: Option<f64>,
    pub alpha_explore: Option<f64>,
    pub alpha_pred: Option<f64>,
    pub rescue_after: Option<i64>,
    pub rescue_region: Option<&'a str>,
    pub mask: Option<&'a Bound<'py, PyAny>>,
    pub model: Option<&'a Bound<'py, PyAny>>,
    pub frame: Option<&'a str>,
}

/// The guidance of a plan, read before the interpreter is detached.
pub(crate) struct GuidanceArgs {
    pub mask: Option<Mask>,
    pub model: ModelArg,
    pub frame: Option<FramePolicy>,
}

/// A count that Python may give negative: the library's types cannot hold it, so the
/// message is written here, in the library's words (`least` is the library's own bound;
/// from zero up the library checks the value itself).
fn count(name: &str, value: Option<i64>, least: i64) -> PyResult<Option<usize>> {
    match value {
        None => Ok(None),
        Some(v) if v >= 0 => usize::try_from(v)
            .map(Some)
            .map_err(|_| plan_error(format!("{name} = {v} is too large"))),
        Some(v) => Err(plan_error(format!(
            "{name} = {v} is invalid; expected at least {least}"
        ))),
    }
}

impl Args<'_, '_> {
    /// The settings and the guidance; names, ranges and the mask array are checked here, the
    /// query and the mask's size on the map later.
    pub(crate) fn parse(&self) -> PyResult<(Settings, GuidanceArgs)> {
        let planner = self.planner.parse::<PlannerKind>().or_raise()?;
        let profile = self.profile.parse::<Profile>().or_raise()?;
        let rescue_region = self
            .rescue_region
            .map(str::parse::<RescueRegion>)
            .transpose()
            .map_err(plan_error)?;
        let defaults = profile.sampler_options();
        let sampler = SamplerOptions {
            neural_alpha: self.neural_alpha.unwrap_or(defaults.neural_alpha),
            alpha_explore: self.alpha_explore.unwrap_or(defaults.alpha_explore),
            alpha_pred: self.alpha_pred.unwrap_or(defaults.alpha_pred),
            rescue_after: count("rescue_after", self.rescue_after, 0)?.or(defaults.rescue_after),
            rescue_region: rescue_region.unwrap_or(defaults.rescue_region),
            ..defaults
        };
        // Zero reaches the library, which refuses it (`max_iterations`, at least 1).
        let iterations = count("iterations", self.iterations, 1)?;
        let settings = Settings {
            planner,
            profile,
            seed: self.seed,
            overrides: ConfigOverrides {
                max_iterations: iterations,
                step: self.step,
                radius: self.radius,
                shortcut: self.shortcut,
            },
            sampler,
        };
        settings.options(None).validate().or_raise()?;
        let frame = self.frame.map(model::frame_policy).transpose()?;
        let mask = match self.mask.filter(|m| !m.is_none()) {
            Some(m) => Some(convert::mask(convert::source(m, "mask")?)?),
            None => None,
        };
        let guidance = GuidanceArgs {
            mask,
            model: ModelArg::from_py(self.model)?,
            frame,
        };
        Ok((settings, guidance))
    }
}

impl Settings {
    /// The plan options for `problem` (`None`: the profile's RRT* settings, for validating
    /// the rest), as `cnrrt plan` builds them from its flags.
    pub(crate) fn options(&self, problem: Option<(&Problem, &OccupancyGrid)>) -> PlanOptions {
        // Without overrides the plan derives the profile's settings itself (and searches the
        // practical profile's walk once, not twice).
        let config = problem
            .filter(|_| self.overrides != ConfigOverrides::default())
            .map(|(problem, grid)| {
                self.overrides
                    .apply(self.profile.config(self.planner, problem, grid))
            });
        PlanOptions {
            config,
            sampler: Some(self.sampler),
            ..PlanOptions::with_profile(self.profile, self.seed)
        }
    }
}

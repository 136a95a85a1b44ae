//! The reliability experiment: both profiles of the learned planners over the fixtures, the
//! map families unlike the generator's, and the Moving AI street maps, each path compared
//! with the LTA* optimum (`cnrrt-bench reliability`, docs/results/practical.md).
//!
//! Two collections of problems exist, and settings are chosen only on the first:
//! - **tune**: made on the fly from seeds no evaluation set uses (polygon maps of seeds
//!   50 000+, synthetic family maps of seeds 60 000+, and generated planning grids of seeds
//!   70 000+ scaled up 1×, 2× and 4× in place of the street maps, and family maps drawn at
//!   448 and 896 cells a side from seeds 75 000+ and 76 000+). No city is tuned on, so
//!   the city crops and the Berlin maps are held out entirely;
//! - **eval**: the committed files (`fixtures/maps`, `fixtures/families`, and the Berlin maps
//!   of `fixtures/movingai` at 256, 512 and 1024), and `large-896`: family maps drawn at 896
//!   cells a side from seeds 86 000+, generated on the fly (the generator is deterministic).
use crate::Posed;
use crate::{BenchError, fixture_problems};
use cnrrt::Query;
use cnrrt::grid::OccupancyGrid;
use cnrrt::grid::families::{Family, FamilyScenario, city_crop, generate_family_map};
use cnrrt::grid::generate::{Density, GeneratorOptions, generate_map};
use cnrrt::grid::io::{self, ScenarioEntry};
use cnrrt::grid::scenarios::load_scenarios;
use cnrrt::{Guidance, PlanOptions, core::Point};
use std::path::{Path, PathBuf};

/// One problem of a set.
#[derive(Clone, Debug)]
pub struct SetProblem {
    /// The set's name (`fixtures-hard`, `maze`, `movingai-1024`, …).
    pub set: String,
    /// The problem's name within the set.
    pub name: String,
    /// The query on its prepared map.
    pub posed: Posed,
}

/// Which collection.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Collection {
    /// Generated from seeds of their own, for choosing settings.
    Tune,
    /// The committed evaluation files, for reporting.
    Eval,
}

impl std::str::FromStr for Collection {
    type Err = String;
    /// `eval` or `tune`.
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "eval" => Ok(Collection::Eval),
            "tune" => Ok(Collection::Tune),
            other => Err(format!(
                "unknown collection {other:?}; expected eval or tune"
            )),
        }
    }
}

impl std::fmt::Display for Collection {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Collection::Eval => "eval",
            Collection::Tune => "tune",
        })
    }
}

/// The repository's `fixtures/` folder.
pub fn fixtures_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

/// The map files of the cities whose crops are evaluated (the others are for tuning and
/// training).
pub const EVAL_CITIES: [&str; 2] = ["Boston_0_256.map", "Paris_0_256.map"];

/// The Moving AI map sizes of the scaling sets.
pub const MOVINGAI_SIZES: [usize; 3] = [256, 512, 1024];

fn fail(path: &Path, reason: impl ToString) -> BenchError {
    BenchError::Fixture {
        path: path.display().to_string(),
        reason: reason.to_string(),
    }
}

fn query(
    set: &str,
    name: String,
    raw: OccupancyGrid,
    margin: f64,
    s: Point,
    g: Point,
) -> Result<SetProblem, BenchError> {
    let posed = Posed::prepare(raw, margin, Query::new(s, g), &name)?;
    Ok(SetProblem {
        set: set.to_string(),
        name,
        posed,
    })
}

/// `count` of the longest queries of `scen`, evenly spread over its last fifth (the highest
/// buckets); a cell (x, y) is the point (x, y), its centre.
pub fn longest_queries(scen: &[ScenarioEntry], count: usize) -> Vec<(Point, Point)> {
    let tail = &scen[scen.len() * 4 / 5..];
    let n = count.min(tail.len());
    (0..n)
        .map(|i| &tail[i * tail.len() / n])
        .map(|e| {
            (
                Point::new(e.start.0 as f64, e.start.1 as f64),
                Point::new(e.goal.0 as f64, e.goal.1 as f64),
            )
        })
        .collect()
}

/// `grid` with every cell repeated `k × k` times.
pub fn upscale(grid: &OccupancyGrid, k: usize) -> OccupancyGrid {
    OccupancyGrid::from_fn(grid.width() * k, grid.height() * k, |r, c| {
        grid.get(r / k, c / k) == Some(true)
    })
    .expect("an upscaled map within MAX_CELLS")
}

/// Loads a family's committed `scenarios.json`.
pub fn family_problems(dir: &Path, family: Family) -> Result<Vec<SetProblem>, BenchError> {
    let folder = dir.join(family.name());
    let scenarios: Vec<FamilyScenario> = load_scenarios(folder.join("scenarios.json"))?;
    scenarios
        .into_iter()
        .map(|s| {
            let raw =
                io::load_map(folder.join(&s.map)).map_err(|e| fail(&folder.join(&s.map), e))?;
            query(
                family.name(),
                format!("{}/{}", family.name(), s.map),
                raw,
                s.margin,
                Point::new(s.start[0], s.start[1]),
                Point::new(s.goal[0], s.goal[1]),
            )
        })
        .collect()
}

/// `count` synthetic family maps drawn at `size` cells a side (the families in turn, seeds
/// `first_seed` on, margin 2), in the set `large-{size}`.
pub fn large_family_problems(
    size: usize,
    first_seed: u64,
    count: usize,
) -> Result<Vec<SetProblem>, BenchError> {
    let large = GeneratorOptions {
        width: size,
        height: size,
        min_distance: 0.45 * ((2 * size * size) as f64).sqrt(),
        ..GeneratorOptions::default()
    };
    (0..count as u64)
        .map(|i| {
            let family = Family::SYNTHETIC[i as usize % Family::SYNTHETIC.len()];
            let seed = first_seed + i;
            let m = generate_family_map(family, seed, &large)
                .map_err(|e| fail(Path::new("generator"), e))?;
            query(
                &format!("large-{size}"),
                format!("{family}/{seed}@{size}"),
                m.raw,
                m.margin,
                m.start,
                m.goal,
            )
        })
        .collect()
}

/// The city of a Moving AI map file (`Boston_0_256.map` → `Boston`).
pub fn city_of_file(file: &str) -> &str {
    file.split('_').next().unwrap_or(file)
}

/// The evaluation city `held_out_sample` crops for `seed` (`Boston`, `Paris`).
pub fn city_name(seed: u64) -> &'static str {
    city_of_file(EVAL_CITIES[seed as usize % EVAL_CITIES.len()])
}

/// A larger held-out sample of every fixture density and every evaluation family, drawn
/// on the fly: `maps` maps per set, seeds `first_seed` on (the same seed in every set; the
/// generator salts each family), margin 2, city crops cut from the evaluation cities in
/// turn, as `cnrrt families` cuts them. The sets are named `{density}` and `{family}`; a
/// city crop's problem name holds its city (`city-crop/Boston/90000`).
/// For measuring a gap more tightly than the committed sets' 6 and 20 maps allow; the seeds
/// must be ones no training set, tuning collection or committed file uses.
pub fn held_out_sample(maps: usize, first_seed: u64) -> Result<Vec<SetProblem>, BenchError> {
    let opts = GeneratorOptions::default();
    let movingai = fixtures_root().join("movingai");
    let cities: Vec<OccupancyGrid> = EVAL_CITIES
        .iter()
        .map(|name| {
            let path = movingai.join(name);
            io::load_map(&path).map_err(|e| fail(&path, e))
        })
        .collect::<Result<_, _>>()?;
    let generated = |e| fail(Path::new("generator"), e);
    let mut out = Vec::new();
    for density in Density::ALL {
        for seed in (0..maps as u64).map(|i| first_seed + i) {
            let m = generate_map(density, seed, &opts).map_err(generated)?;
            let name = format!("{density}/{seed}");
            out.push(query(
                density.name(),
                name,
                m.raw,
                m.margin,
                m.start,
                m.goal,
            )?);
        }
    }
    for family in FAMILIES {
        for seed in (0..maps as u64).map(|i| first_seed + i) {
            let m = match family {
                Family::CityCrop => {
                    city_crop(&cities[seed as usize % EVAL_CITIES.len()], seed, &opts)
                }
                f => generate_family_map(f, seed, &opts),
            }
            .map_err(generated)?;
            let name = match family {
                Family::CityCrop => format!("{family}/{}/{seed}", city_name(seed)),
                _ => format!("{family}/{seed}"),
            };
            out.push(query(
                family.name(),
                name,
                m.raw,
                m.margin,
                m.start,
                m.goal,
            )?);
        }
    }
    Ok(out)
}

/// Every family in evaluation order, city crops last.
pub const FAMILIES: [Family; 5] = [
    Family::ThinWalls,
    Family::Maze,
    Family::Curved,
    Family::Rooms,
    Family::CityCrop,
];

/// The problems of `collection`: per fixture density (`maps_per_set` generated maps for
/// tune), per family (`maps_per_set` maps), and per Moving AI size (`movingai_queries`).
pub fn collection_problems(
    collection: Collection,
    maps_per_set: usize,
    movingai_queries: usize,
) -> Result<Vec<SetProblem>, BenchError> {
    let root = fixtures_root();
    let movingai = root.join("movingai");
    let load = |name: &str| {
        let path = movingai.join(name);
        io::load_map(&path).map_err(|e| fail(&path, e))
    };
    let load_scen = |name: &str| {
        let path = movingai.join(format!("{name}.scen"));
        io::load_scen(&path).map_err(|e| fail(&path, e))
    };
    let opts = GeneratorOptions::default();
    let mut out = Vec::new();
    match collection {
        Collection::Eval => {
            for p in fixture_problems(root.join("maps"))? {
                out.push(SetProblem {
                    set: format!("fixtures-{}", p.density.name()),
                    name: p.name,
                    posed: p.posed,
                });
            }
            for family in FAMILIES {
                out.extend(family_problems(&root.join("families"), family)?);
            }
            for size in MOVINGAI_SIZES {
                let name = format!("Berlin_0_{size}.map");
                // One prepared map answers all of its queries.
                let map = cnrrt::PreparedMap::new(load(&name)?, 0.0).map_err(|source| {
                    BenchError::Plan {
                        problem: name.clone(),
                        source,
                    }
                })?;
                let map = std::sync::Arc::new(map);
                for (i, (s, g)) in longest_queries(&load_scen(&name)?, movingai_queries)
                    .into_iter()
                    .enumerate()
                {
                    let problem = format!("{name}#{i}");
                    out.push(SetProblem {
                        set: format!("movingai-{size}"),
                        posed: Posed::new(map.clone(), Query::new(s, g), &problem)?,
                        name: problem,
                    });
                }
            }
            // The large synthetic maps of the tuning collection, from seeds of their own:
            // generated, not committed (about 2 MB of maps), and held out like the files.
            out.extend(large_family_problems(896, 86_000, movingai_queries)?);
        }
        Collection::Tune => {
            for density in Density::ALL {
                for i in 0..maps_per_set as u64 {
                    let m = generate_map(density, 50_000 + i, &opts)
                        .map_err(|e| fail(Path::new("generator"), e))?;
                    out.push(query(
                        &format!("fixtures-{}", density.name()),
                        format!("{density}/{}", 50_000 + i),
                        m.raw,
                        m.margin,
                        m.start,
                        m.goal,
                    )?);
                }
            }
            for family in Family::SYNTHETIC {
                for i in 0..maps_per_set as u64 {
                    let seed = 60_000 + i;
                    let m = generate_family_map(family, seed, &opts)
                        .map_err(|e| fail(Path::new("generator"), e))?;
                    out.push(query(
                        family.name(),
                        format!("{family}/{seed}"),
                        m.raw,
                        m.margin,
                        m.start,
                        m.goal,
                    )?);
                }
            }
            // Large maps: generated planning grids scaled up (margin 0, as the street maps),
            // so no city is tuned on: the city crops and the Berlin maps stay held out.
            for (k, size) in [(1usize, 256usize), (2, 512), (4, 1024)] {
                for i in 0..movingai_queries as u64 {
                    let seed = 70_000 + i;
                    let planning = if i % 2 == 0 {
                        let m = generate_map(Density::Hard, seed, &opts);
                        m.map(|m| (m.planning, m.start, m.goal))
                    } else {
                        let m = generate_family_map(
                            Family::SYNTHETIC[(i as usize / 2) % 4],
                            seed,
                            &opts,
                        );
                        m.map(|m| (m.planning, m.start, m.goal))
                    }
                    .map_err(|e| fail(Path::new("generator"), e))?;
                    let (grid, s, g) = planning;
                    let up = |p: Point| Point::new(p.x * k as f64, p.y * k as f64);
                    out.push(query(
                        &format!("movingai-{size}"),
                        format!("scaled-{seed}x{k}"),
                        upscale(&grid, k),
                        0.0,
                        up(s),
                        up(g),
                    )?);
                }
            }
            // Large maps drawn at their own size (`large-448`, `large-896`): the synthetic
            // families' 1–3-cell walls and 10–30-cell doors and gaps at full resolution, which
            // squashing cannot recover exactly as it does the scaled grids above.
            for (size, first_seed) in [(448usize, 75_000u64), (896, 76_000)] {
                out.extend(large_family_problems(size, first_seed, movingai_queries)?);
            }
        }
    }
    Ok(out)
}

/// Checks that no two of `problems` share their planning grid: each is a map of its own
/// (the held-out samples' tests).
#[cfg(test)]
pub(crate) fn assert_distinct_maps<'a>(problems: impl IntoIterator<Item = &'a SetProblem>) {
    let problems: Vec<&SetProblem> = problems.into_iter().collect();
    for (i, a) in problems.iter().enumerate() {
        for b in &problems[i + 1..] {
            assert_ne!(
                a.posed.planning(),
                b.posed.planning(),
                "{} {}",
                a.name,
                b.name
            );
        }
    }
}

/// A planner under a profile, with the practical numbers it uses (ablations change them).
#[derive(Clone, Debug)]
pub struct Variant {
    /// The planner.
    pub kind: cnrrt::PlannerKind,
    /// Its profile.
    pub profile: cnrrt::Profile,
    /// The practical numbers (ignored by the paper profile).
    pub settings: cnrrt::PracticalSettings,
    /// The row's label (`convex-neural-rrt-star (practical)`, or an ablation's name).
    pub label: String,
}

impl Variant {
    /// `kind` under `profile` with the default practical numbers.
    pub fn new(kind: cnrrt::PlannerKind, profile: cnrrt::Profile) -> Self {
        Self {
            kind,
            profile,
            settings: cnrrt::PracticalSettings::default(),
            label: format!("{kind} ({profile})"),
        }
    }

    /// The plan options for `problem`: the paper's, or the practical profile with this
    /// variant's numbers.
    pub fn options(
        &self,
        problem: &cnrrt::core::Problem,
        grid: &cnrrt::grid::OccupancyGrid,
    ) -> PlanOptions {
        let base = PlanOptions::with_profile(self.profile, 0);
        match self.profile {
            cnrrt::Profile::Paper => base,
            cnrrt::Profile::Practical => PlanOptions {
                config: Some(self.settings.config(problem, grid)),
                sampler: Some(self.settings.sampler_options()),
                ..base
            },
        }
    }
}

/// One run of a variant on a problem.
#[derive(Clone, Debug, serde::Serialize)]
pub struct ReliabilityRun {
    /// The set.
    pub set: String,
    /// The problem.
    pub problem: String,
    /// The variant's label.
    pub variant: String,
    /// The seed.
    pub seed: u64,
    /// Whether a path was found.
    pub success: bool,
    /// Whether the path passed the brute-force validity reference (true on failure).
    pub valid: bool,
    /// Length / the LTA* length, on success.
    pub ratio: Option<f64>,
    /// Smoothness in radians, on success.
    pub smoothness: Option<f64>,
    /// Seconds of the whole query, inference included.
    pub time_s: f64,
    /// Seconds of inference (learned planners).
    pub inference_s: Option<f64>,
}

/// Where the learned planners' regions come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MaskSource {
    /// The shipped model's prediction (its inference time counted).
    Model,
    /// The training label, made from the exact answer: discs around the LTA* waypoints and
    /// a band along the LTA* path (`cnrrt_dataset::waypoint_mask`, `path_mask`), at no time
    /// cost. The gap between the two is the model's share of a failure.
    Label,
}

impl std::str::FromStr for MaskSource {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "model" => Ok(MaskSource::Model),
            "label" => Ok(MaskSource::Label),
            _ => Err(format!(
                "unknown mask source {s:?}; expected model or label"
            )),
        }
    }
}

/// The label of [`MaskSource::Label`] for `query`, from its LTA* solution.
pub fn label_prediction(
    grid: &cnrrt::grid::OccupancyGrid,
    lta: &cnrrt::lta::LtaSolution,
) -> cnrrt::Prediction {
    let ones = |m: Vec<u8>| m.into_iter().map(f32::from).collect::<Vec<f32>>();
    let waypoint = ones(cnrrt_dataset::waypoint_mask(grid, lta.waypoints()));
    let path = ones(cnrrt_dataset::path_mask(grid, &lta.solution.path));
    cnrrt::Prediction::from_probabilities(grid.width(), grid.height(), waypoint, path)
        .expect("masks of the grid's size")
}

/// How well one problem's regions cover its LTA* waypoints.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Coverage {
    /// The set.
    pub set: String,
    /// The problem.
    pub problem: String,
    /// Intermediate LTA* waypoints inside the thresholded waypoint region.
    pub covered: usize,
    /// Intermediate LTA* waypoints.
    pub waypoints: usize,
}

/// `(covered, all)`: how many intermediate vertices of `path` lie in the waypoint region of
/// `prediction` thresholded at `threshold` (the dataset's waypoint recall, docs/dataset.md;
/// a vertex is a corner cell's centre, so its cell is `(round(y), round(x))`).
///
/// ```
/// use cnrrt::{Prediction, core::Point};
/// use cnrrt_bench::reliability::waypoint_coverage;
/// let p = Prediction::from_probabilities(3, 1, vec![0.0, 0.9, 0.2], vec![0.0; 3]).unwrap();
/// let path = [Point::new(0.0, 0.0), Point::new(1.0, 0.0), Point::new(2.0, 0.0), Point::new(0.0, 0.0)];
/// assert_eq!(waypoint_coverage(&p, &path, 0.5), (1, 2));
/// ```
pub fn waypoint_coverage(
    prediction: &cnrrt::Prediction,
    path: &[Point],
    threshold: f32,
) -> (usize, usize) {
    let probabilities = prediction.probabilities(cnrrt::MaskKind::Waypoint);
    let inner = if path.len() > 2 {
        &path[1..path.len() - 1]
    } else {
        &[][..]
    };
    let covered = inner
        .iter()
        .filter(|p| {
            let (col, row) = (p.x.round(), p.y.round());
            col >= 0.0
                && row >= 0.0
                && (col as usize) < prediction.width()
                && (row as usize) < prediction.height()
                && probabilities[row as usize * prediction.width() + col as usize] >= threshold
        })
        .count();
    (covered, inner.len())
}

/// The waypoint recall over the problems `keep` selects: covered over all waypoints (`None`
/// when they have none).
pub fn recall_of(coverage: &[Coverage], keep: impl Fn(&Coverage) -> bool) -> Option<f64> {
    let (covered, all) = coverage
        .iter()
        .filter(|c| keep(c))
        .fold((0, 0), |(a, b), c| (a + c.covered, b + c.waypoints));
    (all > 0).then(|| covered as f64 / all as f64)
}

/// What [`run_reliability`] measured.
#[derive(Clone, Debug, Default)]
pub struct ReliabilityResult {
    /// Every variant's runs.
    pub runs: Vec<ReliabilityRun>,
    /// LTA*'s run per problem.
    pub optimum: Vec<ReliabilityRun>,
    /// Per problem, the coverage of the LTA* waypoints by the regions the planners used.
    pub coverage: Vec<Coverage>,
}

/// Runs every variant on every problem with seeds `0..seeds`, one at a time. The regions
/// are predicted once per problem (or made from the label) and serve every seed and
/// variant, the prediction's measured time added to each run; LTA* runs three times per
/// problem and its median time is reported.
pub fn run_reliability(
    problems: &[SetProblem],
    variants: &[Variant],
    seeds: u64,
    predictor: &cnrrt::Predictor,
    source: MaskSource,
    mut progress: impl FnMut(usize),
) -> Result<ReliabilityResult, BenchError> {
    use cnrrt::PlannerKind;
    use cnrrt::grid::reference::is_valid_path_brute_force;
    let mut runs = Vec::new();
    let mut optimum_runs = Vec::new();
    let mut coverage = Vec::new();
    let mut done = 0;
    for p in problems {
        let failed = |source| BenchError::Plan {
            problem: p.name.clone(),
            source,
        };
        let exact = PlanOptions::paper(0);
        let mut lta: Vec<cnrrt::core::Solution> = (0..3)
            .map(|_| {
                let plan = p.posed.plan(PlannerKind::LtaStar, Guidance::None, &exact);
                plan.map(|plan| plan.solution)
            })
            .collect::<Result<_, _>>()
            .map_err(failed)?;
        lta.sort_by_key(|s| s.elapsed);
        let optimum = lta[1].length;
        optimum_runs.push(ReliabilityRun {
            set: p.set.clone(),
            problem: p.name.clone(),
            variant: "lta-star".into(),
            seed: 0,
            success: lta[1].is_success(),
            valid: !lta[1].is_success()
                || is_valid_path_brute_force(p.posed.planning(), &lta[1].path),
            ratio: lta[1].is_success().then_some(1.0),
            smoothness: lta[1].smoothness.is_finite().then_some(lta[1].smoothness),
            time_s: lta[1].elapsed.as_secs_f64(),
            inference_s: None,
        });
        let prediction = match source {
            MaskSource::Model => (p.posed.map)
                .predict(predictor, &p.posed.query)
                .map_err(failed)?,
            MaskSource::Label => {
                let exact = (p.posed.map.lta().search(&p.posed.problem))
                    .map_err(|e| failed(cnrrt::PlanError::from(e)))?;
                label_prediction(p.posed.planning(), &exact)
            }
        };
        let (covered, waypoints) =
            waypoint_coverage(&prediction, &lta[1].path, PlanOptions::default().threshold);
        coverage.push(Coverage {
            set: p.set.clone(),
            problem: p.name.clone(),
            covered,
            waypoints,
        });
        // Neural Connect's joined regions (Neural Informed RRT* only), made once per problem.
        let mut connected: Option<cnrrt::Prediction> = None;
        for v in variants {
            let options = v.options(&p.posed.problem, p.posed.planning());
            let regions = match (v.kind, source, &options.neural_connect) {
                (cnrrt::PlannerKind::NeuralInformedRrtStar, MaskSource::Model, Some(connect)) => {
                    if connected.is_none() {
                        let (s, g) = (p.posed.problem.start, p.posed.problem.goal);
                        let first = prediction.clone();
                        let grid = p.posed.planning();
                        let joined = cnrrt::neural_connect(predictor, grid, &s, &g, first, connect)
                            .map_err(failed)?;
                        connected = Some(joined.prediction);
                    }
                    connected.as_ref().expect("made above")
                }
                _ => &prediction,
            };
            for seed in 0..seeds {
                let options = PlanOptions {
                    seed,
                    ..options.clone()
                };
                let guidance = Guidance::Prediction(regions);
                let s = p
                    .posed
                    .plan(v.kind, guidance, &options)
                    .map_err(failed)?
                    .solution;
                let success = s.is_success();
                runs.push(ReliabilityRun {
                    set: p.set.clone(),
                    problem: p.name.clone(),
                    variant: v.label.clone(),
                    seed,
                    success,
                    valid: !success || is_valid_path_brute_force(p.posed.planning(), &s.path),
                    ratio: (success && optimum.is_finite()).then(|| s.length / optimum),
                    smoothness: success.then_some(s.smoothness),
                    time_s: s.elapsed.as_secs_f64(),
                    inference_s: s.inference.map(|d| d.as_secs_f64()),
                });
                done += 1;
                progress(done);
            }
        }
    }
    Ok(ReliabilityResult {
        runs,
        optimum: optimum_runs,
        coverage,
    })
}

/// The median of `values` (`None` when empty).
pub fn median(mut values: Vec<f64>) -> Option<f64> {
    if values.is_empty() {
        return None;
    }
    values.sort_by(f64::total_cmp);
    let n = values.len();
    Some(if n % 2 == 1 {
        values[n / 2]
    } else {
        0.5 * (values[n / 2 - 1] + values[n / 2])
    })
}

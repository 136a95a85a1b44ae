//! The `cnrrt` command line (docs/conventions.md "The command-line contract").
//!
//! Every failure prints one line on stderr and exits non-zero; nothing panics.
use clap::{Parser, Subcommand};
use cnrrt::core::Point;
use cnrrt::{PlannerKind, Query, SamplerOptions, plan_with_options};
use cnrrt_corners::convex_corners;
use cnrrt_corners::generate::{
    Density, GeneratorOptions, Scenario, benchmark_set, generate_map, scenarios_to_json,
};
use cnrrt_grid::{DEFAULT_MARGIN, Mask, OccupancyGrid, io};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Writes to stdout; a closed pipe (`cnrrt corners ... | head`) ends the program quietly
/// instead of panicking, any other write error is reported on stderr.
fn write_stdout(args: std::fmt::Arguments<'_>) {
    use std::io::Write;
    let mut stdout = std::io::stdout().lock();
    if let Err(e) = stdout.write_fmt(args).and_then(|()| stdout.flush()) {
        if e.kind() != std::io::ErrorKind::BrokenPipe {
            eprintln!("error: cannot write to stdout: {e}");
            std::process::exit(1);
        }
        std::process::exit(0);
    }
}

macro_rules! out {
    ($($t:tt)*) => { write_stdout(format_args!($($t)*)) };
}

macro_rules! outln {
    ($($t:tt)*) => { write_stdout(format_args!("{}\n", format_args!($($t)*))) };
}

#[derive(Parser)]
#[command(
    name = "cnrrt",
    version,
    about = "Convex-Neural RRT* and its baselines on 2D occupancy grids"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print a map's size and occupied fraction (and the inflated fraction with --margin).
    Info {
        /// Map file: .png, .pgm, .yaml (ROS map_server) or .map (Moving AI).
        #[arg(long)]
        map: PathBuf,
        /// Safety margin r_c in cells.
        #[arg(long, allow_negative_numbers = true)]
        margin: Option<f64>,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Write the map inflated by the safety margin.
    Inflate {
        /// Map file to read.
        #[arg(long)]
        map: PathBuf,
        /// Safety margin r_c in cells.
        #[arg(long, default_value_t = DEFAULT_MARGIN, allow_negative_numbers = true)]
        margin: f64,
        /// Output file; its extension picks the format (.png, .pgm, .map, .yaml).
        #[arg(long)]
        out: PathBuf,
    },
    /// Print the convex corners of the map inflated by the margin (row-major).
    Corners {
        /// Map file to read.
        #[arg(long)]
        map: PathBuf,
        /// Safety margin r_c in cells.
        #[arg(long, default_value_t = DEFAULT_MARGIN, allow_negative_numbers = true)]
        margin: f64,
        /// Print `{"margin": R, "corners": [[x, y], ...]}` instead of one `x,y` per line.
        #[arg(long)]
        json: bool,
    },
    /// Generate a seeded 224x224 benchmark-style map (and optionally its scenario file).
    Generate {
        /// sparse, medium or hard.
        #[arg(long)]
        density: Density,
        /// Seed: the same seed gives the same map on any machine.
        #[arg(long, allow_negative_numbers = true)]
        seed: u64,
        /// Output image (.png or .pgm; any map format works).
        #[arg(long)]
        out: PathBuf,
        /// Also write a scenarios JSON array with this map's start, goal and margin.
        #[arg(long)]
        scenario: Option<PathBuf>,
        /// Safety margin r_c the start and goal must be valid under.
        #[arg(long, default_value_t = DEFAULT_MARGIN, allow_negative_numbers = true)]
        margin: f64,
    },
    /// Plan a path and print it (docs/conventions.md "The command-line contract").
    Plan {
        /// Map file to read.
        #[arg(long)]
        map: PathBuf,
        /// Start as X,Y in cells (x along columns, y along rows).
        #[arg(long, value_parser = parse_xy, allow_hyphen_values = true)]
        start: [f64; 2],
        /// Goal as X,Y in cells.
        #[arg(long, value_parser = parse_xy, allow_hyphen_values = true)]
        goal: [f64; 2],
        /// rrt-star, informed-rrt-star, neural-rrt-star, neural-informed-rrt-star,
        /// convex-neural-rrt-star or lta-star.
        #[arg(long)]
        planner: PlannerKind,
        /// Safety margin r_c in cells.
        #[arg(long, default_value_t = DEFAULT_MARGIN, allow_negative_numbers = true)]
        margin: f64,
        /// Seed of the random stream: the same seed gives the same path on any machine.
        #[arg(long, default_value_t = 0, allow_negative_numbers = true)]
        seed: u64,
        /// Predicted region for the learned planners: a PNG/PGM the size of the map, light
        /// pixels (>= 128) predicted. Without it they run the shipped model.
        #[arg(long)]
        mask: Option<PathBuf>,
        /// Guidance model (ONNX) for the learned planners; default: the lookup of
        /// docs/decisions.md ($CNRRT_MODEL, then fixtures/models/guidance.onnx).
        #[arg(long)]
        model: Option<PathBuf>,
        /// How the model sees a map larger than 224 cells a side: squash (default: downscaled
        /// to 224), native (the map's own resolution, up to 1024 a side) or native:N (up to N).
        #[arg(long)]
        frame: Option<String>,
        /// practical (default: budgets that follow the map, the completeness share, path
        /// smoothing; docs/decisions.md) or paper (the paper's algorithm and numbers exactly).
        #[arg(long, default_value = "practical")]
        profile: cnrrt::Profile,
        /// Iterations N_iter (paper: 1000; practical: from the start-goal distance).
        #[arg(long, allow_negative_numbers = true)]
        iterations: Option<usize>,
        /// Step eta (paper: 5).
        #[arg(long, allow_negative_numbers = true)]
        step: Option<f64>,
        /// Neighbour radius r_near (paper: 7).
        #[arg(long, allow_negative_numbers = true)]
        radius: Option<f64>,
        /// Shortcut the path after planning (off in the paper).
        #[arg(long)]
        shortcut: bool,
        /// Neural and Neural Informed RRT*: probability of sampling the predicted region
        /// (paper: 0.5).
        #[arg(long, allow_negative_numbers = true)]
        neural_alpha: Option<f64>,
        /// Convex-Neural RRT*: probability of a corner outside the hull (paper: 0.2).
        #[arg(long, allow_negative_numbers = true)]
        alpha_explore: Option<f64>,
        /// Convex-Neural RRT*: inside the hull, probability of a predicted corner (paper: 0.5).
        #[arg(long, allow_negative_numbers = true)]
        alpha_pred: Option<f64>,
        /// Convex-Neural RRT*: mix in rescue samples (see --rescue-region) after this many
        /// iterations without a path (off in the paper; docs/decisions.md).
        #[arg(long)]
        rescue_after: Option<usize>,
        /// Convex-Neural RRT*: what the rescue samples, uniform (default) or path-region (the
        /// model's predicted path region, or the --mask given).
        #[arg(long)]
        rescue_region: Option<cnrrt::RescueRegion>,
        /// Also draw the plan (obstacles, margin, corners, prediction, hull, tree, path):
        /// SVG, or PNG when the file name ends in .png.
        #[arg(long)]
        svg: Option<PathBuf>,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// Generate the training dataset (maps, LTA* labels) as .npy files and index.json.
    Dataset {
        /// Output folder.
        #[arg(long)]
        out: PathBuf,
        /// Maps to generate (kinds cycle sparse, medium, hard, then each of --families).
        #[arg(long, default_value_t = 400)]
        maps: usize,
        /// Start-goal pairs per map.
        #[arg(long, default_value_t = 10)]
        pairs: usize,
        /// Seed of the first map (map i uses first_seed + i).
        #[arg(long, default_value_t = 10_000)]
        first_seed: u64,
        /// Map families to mix in (comma-separated: thin-walls, maze, curved, rooms,
        /// city-crop); none by default.
        #[arg(long, value_delimiter = ',')]
        families: Vec<cnrrt_corners::families::Family>,
        /// City maps the city-crop family crops (comma-separated files), e.g.
        /// fixtures/movingai/Berlin_0_1024.map.
        #[arg(long, value_delimiter = ',')]
        cities: Vec<PathBuf>,
    },
    /// Regenerate the evaluation maps of the families unlike the benchmark generator's
    /// (thin walls, mazes, curved obstacles, rooms, city crops) into a folder
    /// (fixtures/families), one subfolder and scenarios.json per family.
    Families {
        /// Output folder.
        #[arg(long, default_value = "fixtures/families")]
        out: PathBuf,
        /// Maps per family (seeds 1..=maps).
        #[arg(long, default_value_t = 20)]
        maps: u64,
        /// Folder with the city maps cropped for the city-crop family (Boston_0_256.map and
        /// Paris_0_256.map; the maps alternate).
        #[arg(long, default_value = "fixtures/movingai")]
        cities: PathBuf,
    },
    /// Regenerate the 18 benchmark maps and scenarios.json into a folder (fixtures/maps).
    Fixtures {
        /// Output folder.
        #[arg(long, default_value = "fixtures/maps")]
        out: PathBuf,
    },
}

/// A failure to report: one line, exit status 1.
struct Failure(String);

impl<E: std::fmt::Display> From<E> for Failure {
    fn from(e: E) -> Self {
        Failure(e.to_string())
    }
}

/// Where a learned planner's prediction comes from, and its sampling probabilities.
struct Guidance<'a> {
    mask: Option<PathBuf>,
    model: Option<&'a Path>,
    /// The frame policy's name (`--frame`), parsed where the model is loaded.
    frame: Option<String>,
    sampler: SamplerOptions,
}

/// Plans with a given mask, or (for the learned planners without one) with the shipped model;
/// returns the solution and the mask the planner followed (for the picture).
fn plan_query(
    planner: PlannerKind,
    query: &Query,
    guidance: Guidance<'_>,
    config: &cnrrt::core::RrtStarConfig,
    seed: u64,
) -> Result<(cnrrt::core::Solution, Option<Mask>), Failure> {
    let Guidance {
        mask,
        model,
        frame,
        sampler,
    } = guidance;
    // Bad probabilities and frame policies are reported before any file is read or model run.
    sampler.validate()?;
    #[cfg(feature = "neural")]
    let frame = frame.map(|f| f.parse::<cnrrt::FramePolicy>()).transpose()?;
    let mask = mask.map(Mask::load).transpose()?;
    if mask.is_some() || !planner.needs_prediction() {
        let s = plan_with_options(planner, query, mask.as_ref(), &sampler, config, seed)?;
        return Ok((s, mask));
    }
    #[cfg(feature = "neural")]
    {
        let mut predictor = cnrrt::load_predictor(model)?;
        if let Some(frame) = frame {
            predictor = predictor.with_frame_policy(frame);
        }
        let options = cnrrt::GuidedOptions {
            sampler,
            ..Default::default()
        };
        let prediction = cnrrt::predict_for(planner, &predictor, query, &options)?;
        let s = cnrrt::plan_with_prediction(planner, query, &prediction, &options, config, seed)?;
        let region = cnrrt::region_of(planner).map(|k| prediction.mask(k, options.threshold));
        Ok((s, region))
    }
    #[cfg(not(feature = "neural"))]
    {
        let _ = (model, frame);
        Err(cnrrt::PlanError::Unavailable(planner).into())
    }
}

/// Draws a plan as SVG: corners always, the prediction and (for Convex-Neural RRT*) its
/// corners and hull when a mask was given.
fn write_picture(
    file: &Path,
    planner: PlannerKind,
    query: &Query,
    mask: Option<&Mask>,
    s: &cnrrt::core::Solution,
) -> Result<(), Failure> {
    let picture = cnrrt::picture::plan_picture(planner, query, mask, s);
    cnrrt::picture::write_picture(file, &picture.to_svg())
        .map_err(|e| Failure(format!("{}: cannot write: {e}", file.display())))
}

/// `X,Y` as two finite numbers.
fn parse_xy(text: &str) -> Result<[f64; 2], String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let expected = "expected X,Y (two numbers, x along columns, y along rows)";
    let [x, y] = parts.as_slice() else {
        return Err(format!("{text:?}: {expected}"));
    };
    let num = |v: &str| {
        v.parse::<f64>()
            .map_err(|_| format!("{text:?}: {expected}"))
    };
    let (x, y) = (num(x)?, num(y)?);
    if !(x.is_finite() && y.is_finite()) {
        return Err(format!("{text:?}: {expected}, both finite"));
    }
    Ok([x, y])
}

/// `file` relative to the folder of `anchor` when it lies below it, else as given.
fn relative_to(file: &Path, anchor: &Path) -> String {
    let base = anchor.parent().unwrap_or(Path::new(""));
    file.strip_prefix(base)
        .unwrap_or(file)
        .to_string_lossy()
        .replace('\\', "/")
}

fn write_json(path: &Path, scenarios: &[Scenario]) -> Result<(), Failure> {
    std::fs::write(path, scenarios_to_json(scenarios))
        .map_err(|e| Failure(format!("{}: cannot write: {e}", path.display())))
}

/// Writes the benchmark set into `dir` (docs/conventions.md "Scenario files").
fn write_fixtures(dir: &Path) -> Result<Vec<Scenario>, Failure> {
    let options = GeneratorOptions::default();
    let mut scenarios = Vec::new();
    for (density, seed, name) in benchmark_set() {
        let map = generate_map(density, seed, &options)?;
        let path = dir.join(&name);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)
                .map_err(|e| Failure(format!("{}: cannot create: {e}", parent.display())))?;
        }
        io::save_map(&map.raw, &path)?;
        scenarios.push(map.scenario(name));
    }
    write_json(&dir.join("scenarios.json"), &scenarios)?;
    Ok(scenarios)
}

/// The cities whose crops make the city-crop evaluation family (Berlin is kept for the
/// full-size street maps).
const CROP_CITIES: [&str; 2] = ["Boston_0_256.map", "Paris_0_256.map"];

/// Writes `maps` maps of every family into `dir/<family>/`, with a scenarios.json each.
fn write_families(dir: &Path, maps: u64, cities: &Path) -> Result<usize, Failure> {
    use cnrrt_corners::families::{Family, city_crop, generate_family_map};
    let options = GeneratorOptions::default();
    let sources: Vec<OccupancyGrid> = CROP_CITIES
        .iter()
        .map(|c| load(&cities.join(c)))
        .collect::<Result<_, _>>()?;
    let mut written = 0;
    for family in Family::SYNTHETIC.into_iter().chain([Family::CityCrop]) {
        let folder = dir.join(family.name());
        std::fs::create_dir_all(&folder)
            .map_err(|e| Failure(format!("{}: cannot create: {e}", folder.display())))?;
        let mut scenarios = Vec::new();
        for seed in 1..=maps {
            let map = match family {
                Family::CityCrop => {
                    city_crop(&sources[(seed as usize) % sources.len()], seed, &options)?
                }
                f => generate_family_map(f, seed, &options)?,
            };
            let name = format!("map{seed}.png");
            io::save_map(&map.raw, folder.join(&name))?;
            scenarios.push(map.scenario(name));
            written += 1;
        }
        let path = folder.join("scenarios.json");
        std::fs::write(&path, scenarios_to_json(&scenarios))
            .map_err(|e| Failure(format!("{}: cannot write: {e}", path.display())))?;
    }
    Ok(written)
}

fn load(path: &PathBuf) -> Result<OccupancyGrid, Failure> {
    Ok(io::load_map(path)?)
}

fn run(cli: Cli) -> Result<(), Failure> {
    match cli.command {
        Command::Info { map, margin, json } => {
            let grid = load(&map)?;
            let inflated = margin.map(|m| grid.inflate(m)).transpose()?;
            if json {
                let mut obj = serde_json::json!({
                    "map": map.display().to_string(),
                    "width": grid.width(),
                    "height": grid.height(),
                    "occupied_fraction": grid.occupied_fraction(),
                });
                if let (Some(m), Some(g)) = (margin, &inflated) {
                    obj["margin"] = serde_json::json!(m);
                    obj["inflated_occupied_fraction"] = serde_json::json!(g.occupied_fraction());
                }
                outln!("{obj}");
            } else {
                outln!("map: {}", map.display());
                outln!(
                    "size: {} x {} (width x height)",
                    grid.width(),
                    grid.height()
                );
                outln!("occupied: {:.4}", grid.occupied_fraction());
                if let (Some(m), Some(g)) = (margin, &inflated) {
                    outln!("margin: {m}");
                    outln!("inflated occupied: {:.4}", g.occupied_fraction());
                }
            }
            Ok(())
        }
        Command::Inflate { map, margin, out } => {
            let grid = load(&map)?.inflate(margin)?;
            io::save_map(&grid, &out)?;
            Ok(())
        }
        Command::Corners { map, margin, json } => {
            let grid = load(&map)?.inflate(margin)?;
            let corners = convex_corners(&grid);
            if json {
                let points: Vec<[f64; 2]> =
                    corners.iter().map(|c| [c.point().x, c.point().y]).collect();
                outln!(
                    "{}",
                    serde_json::json!({ "margin": margin, "corners": points })
                );
            } else {
                let mut out = String::with_capacity(corners.len() * 8);
                for c in &corners {
                    out.push_str(&format!("{},{}\n", c.col, c.row));
                }
                out!("{out}");
            }
            Ok(())
        }
        Command::Generate {
            density,
            seed,
            out,
            scenario,
            margin,
        } => {
            let options = GeneratorOptions {
                margin,
                ..GeneratorOptions::default()
            };
            let map = generate_map(density, seed, &options)?;
            io::save_map(&map.raw, &out)?;
            if let Some(path) = scenario {
                let name = relative_to(&out, &path);
                write_json(&path, &[map.scenario(name)])?;
            }
            outln!(
                "{}: {density} seed {seed}, start {},{} goal {},{}",
                out.display(),
                map.start.x,
                map.start.y,
                map.goal.x,
                map.goal.y
            );
            Ok(())
        }
        Command::Plan {
            map,
            start,
            goal,
            planner,
            margin,
            seed,
            mask,
            model,
            frame,
            profile,
            iterations,
            step,
            radius,
            shortcut,
            neural_alpha,
            alpha_explore,
            alpha_pred,
            rescue_after,
            rescue_region,
            svg,
            json,
        } => {
            let raw = load(&map)?;
            let query = Query::new(
                raw,
                margin,
                Point::new(start[0], start[1]),
                Point::new(goal[0], goal[1]),
            )?;
            let mut config = profile.config(planner, &query.problem);
            config.max_iterations = iterations.unwrap_or(config.max_iterations);
            config.step = step.unwrap_or(config.step);
            config.radius = radius.unwrap_or(config.radius);
            config.shortcut |= shortcut;
            config.record_tree = svg.is_some();
            let defaults = profile.sampler_options();
            let sampler = SamplerOptions {
                neural_alpha: neural_alpha.unwrap_or(defaults.neural_alpha),
                alpha_explore: alpha_explore.unwrap_or(defaults.alpha_explore),
                alpha_pred: alpha_pred.unwrap_or(defaults.alpha_pred),
                rescue_after: rescue_after.or(defaults.rescue_after),
                rescue_region: rescue_region.unwrap_or(defaults.rescue_region),
                ..defaults
            };
            let guidance = Guidance {
                mask,
                model: model.as_deref(),
                frame,
                sampler,
            };
            let (s, mask) = plan_query(planner, &query, guidance, &config, seed)?;
            if let Some(file) = &svg {
                write_picture(file, planner, &query, mask.as_ref(), &s)?;
            }
            let finite = |v: f64| v.is_finite().then_some(v);
            if json {
                let path: Vec<[f64; 2]> = s.path.iter().map(|p| [p.x, p.y]).collect();
                let out = serde_json::json!({
                    "planner": planner.name(),
                    "profile": profile.name(),
                    "map": map.display().to_string(),
                    "margin": margin,
                    "seed": seed,
                    "start": start,
                    "goal": goal,
                    "success": s.is_success(),
                    "path": path,
                    "length": finite(s.length),
                    "smoothness": finite(s.smoothness),
                    "time_s": s.elapsed.as_secs_f64(),
                    "iterations": s.iterations,
                    "inference_s": s.inference.map(|d| d.as_secs_f64()),
                });
                outln!("{out}");
            } else {
                outln!("planner: {planner}");
                outln!("success: {}", s.is_success());
                if s.is_success() {
                    outln!("length: {:.3}", s.length);
                    outln!("smoothness: {:.3}", s.smoothness);
                    let pts: Vec<String> =
                        s.path.iter().map(|p| format!("{},{}", p.x, p.y)).collect();
                    outln!("path: {}", pts.join(" "));
                }
                outln!("iterations: {}", s.iterations);
                outln!("time: {:.6} s", s.elapsed.as_secs_f64());
                if let Some(d) = s.inference {
                    outln!("inference: {:.6} s", d.as_secs_f64());
                }
            }
            Ok(())
        }
        Command::Dataset {
            out,
            maps,
            pairs,
            first_seed,
            families,
            cities,
        } => {
            let cities = cities.iter().map(load).collect::<Result<Vec<_>, _>>()?;
            let options = cnrrt_dataset::DatasetOptions {
                maps,
                pairs_per_map: pairs,
                first_seed,
                families,
                cities,
                ..Default::default()
            };
            let bar = indicatif::ProgressBar::new(maps as u64);
            bar.set_style(
                indicatif::ProgressStyle::with_template(
                    "{elapsed_precise} [{bar:40}] {pos}/{len} maps ({eta} left)",
                )
                .map_err(|e| Failure(e.to_string()))?
                .progress_chars("=> "),
            );
            let data = cnrrt_dataset::build(&options, |done| bar.set_position(done as u64))?;
            bar.finish_and_clear();
            cnrrt_dataset::write(&data, &out)?;
            outln!(
                "{}: {} maps, {} samples in {:.1} s ({} threads)",
                out.display(),
                data.maps.len(),
                data.samples.len(),
                data.seconds,
                rayon::current_num_threads()
            );
            Ok(())
        }
        Command::Families { out, maps, cities } => {
            let n = write_families(&out, maps, &cities)?;
            outln!(
                "{}: {n} maps in 5 families, a scenarios.json each",
                out.display()
            );
            Ok(())
        }
        Command::Fixtures { out } => {
            let scenarios = write_fixtures(&out)?;
            outln!(
                "{}: {} maps and scenarios.json",
                out.display(),
                scenarios.len()
            );
            Ok(())
        }
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                out!("{e}");
                return ExitCode::SUCCESS;
            }
            // One line: clap's message (which names the argument and what was expected),
            // without its usage and help hints.
            let text = e.to_string();
            let line = text
                .lines()
                .map(str::trim)
                .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more"))
                .filter(|l| !l.is_empty() && !l.starts_with("tip:"))
                .collect::<Vec<_>>()
                .join(" ");
            eprintln!(
                "{}",
                if line.is_empty() {
                    "error: invalid arguments"
                } else {
                    &line
                }
            );
            return ExitCode::from(2);
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure(message)) => {
            eprintln!("error: {}", message.replace('\n', " "));
            ExitCode::FAILURE
        }
    }
}

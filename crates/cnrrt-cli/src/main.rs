//! The `cnrrt` command line (docs/conventions.md "The command-line contract").
//!
//! Every failure prints one line on stderr and exits non-zero; nothing panics.
use clap::{Parser, Subcommand};
use cnrrt_corners::convex_corners;
use cnrrt_grid::generate::{Density, GeneratorOptions, Scenario, benchmark_set, generate_map};
use cnrrt_grid::scenarios::scenarios_to_json;
use cnrrt_grid::{DEFAULT_MARGIN, OccupancyGrid, io};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

mod batch;
mod planning;
use planning::{PlanArgs, Session, plan_json};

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
        /// Start as X,Y in cells (x along columns, y along rows).
        #[arg(long, value_parser = parse_xy, allow_hyphen_values = true)]
        start: [f64; 2],
        /// Goal as X,Y in cells.
        #[arg(long, value_parser = parse_xy, allow_hyphen_values = true)]
        goal: [f64; 2],
        #[command(flatten)]
        args: PlanArgs,
        /// Also draw the plan (obstacles, margin, corners, prediction, hull, tree, path):
        /// SVG, or PNG when the file name ends in .png.
        #[arg(long)]
        svg: Option<PathBuf>,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// Plan many queries on one map: the map is prepared and the model loaded once. Prints
    /// one JSON line with prepare_s, then one per query in the fields of `plan --json`.
    Batch {
        /// The queries: a Moving AI .scen of the map, or a JSON array of
        /// {"start": [x, y], "goal": [x, y]} objects (a scenarios.json works) or
        /// [[x, y], [x, y]] pairs.
        #[arg(long)]
        scen: PathBuf,
        #[command(flatten)]
        args: PlanArgs,
        /// Threads that plan on the one prepared map (the output keeps the queries' order).
        #[arg(long, default_value_t = 1)]
        threads: usize,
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
        families: Vec<cnrrt_grid::families::Family>,
        /// City maps the city-crop family crops, in turn (comma-separated files), e.g. Berlin at
        /// three scales: fixtures/movingai/Berlin_0_256.map,…/Berlin_0_512.map,…/Berlin_0_1024.map.
        /// index.json names each crop's file.
        #[arg(long, value_delimiter = ',')]
        cities: Vec<PathBuf>,
        /// Turn each city crop by a random angle (mirrored at random) instead of one of the
        /// square's 8 orientations, so axis-aligned street maps also give diagonal streets.
        #[arg(long)]
        rotate_city_crops: bool,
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
    use cnrrt_grid::families::{Family, city_crop, generate_family_map};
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
            start,
            goal,
            args,
            svg,
            json,
        } => {
            let mut session = Session::prepare(&args, cnrrt::Preparation::Light, svg.is_some())?;
            let query = cnrrt::Query::from_xy(start, goal);
            // A bad start or goal is reported before the options, the mask or the model.
            session.map.problem(&query)?;
            session.load_guidance()?;
            let plan = session.plan(&query)?;
            if let Some(file) = &svg {
                let picture = cnrrt::picture::plan_picture(&session.map, &plan);
                cnrrt::picture::write_picture(file, &picture.to_svg())
                    .map_err(|e| Failure(format!("{}: cannot write: {e}", file.display())))?;
            }
            let s = &plan.solution;
            if json {
                outln!("{}", plan_json(&args, &args.map, &plan));
            } else {
                outln!("planner: {}", args.planner);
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
        Command::Batch {
            scen,
            args,
            threads,
        } => {
            for line in batch::run(&args, &scen, threads)? {
                outln!("{line}");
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
            rotate_city_crops,
        } => {
            let city_names = cities
                .iter()
                .map(|p| {
                    p.file_name()
                        .unwrap_or(p.as_os_str())
                        .to_string_lossy()
                        .into_owned()
                })
                .collect();
            let cities = cities.iter().map(load).collect::<Result<Vec<_>, _>>()?;
            let options = cnrrt_dataset::DatasetOptions {
                maps,
                pairs_per_map: pairs,
                first_seed,
                families,
                cities,
                city_names,
                rotate_city_crops,
                ..Default::default()
            };
            let bar = cnrrt_dataset::progress_bar(maps, "maps");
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

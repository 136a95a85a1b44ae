//! The `cnrrt` command line (SPEC.md "Command-line contract").
//!
//! Every failure prints one line on stderr and exits non-zero; nothing panics.
use clap::{Parser, Subcommand};
use cnrrt_grid::{DEFAULT_MARGIN, OccupancyGrid, io};
use std::path::PathBuf;
use std::process::ExitCode;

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
        #[arg(long)]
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
        #[arg(long, default_value_t = DEFAULT_MARGIN)]
        margin: f64,
        /// Output file; its extension picks the format (.png, .pgm, .map, .yaml).
        #[arg(long)]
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
                println!("{obj}");
            } else {
                println!("map: {}", map.display());
                println!(
                    "size: {} x {} (width x height)",
                    grid.width(),
                    grid.height()
                );
                println!("occupied: {:.4}", grid.occupied_fraction());
                if let (Some(m), Some(g)) = (margin, &inflated) {
                    println!("margin: {m}");
                    println!("inflated occupied: {:.4}", g.occupied_fraction());
                }
            }
            Ok(())
        }
        Command::Inflate { map, margin, out } => {
            let grid = load(&map)?.inflate(margin)?;
            io::save_map(&grid, &out)?;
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
                print!("{e}");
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

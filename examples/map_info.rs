//! Load a map file, inflate it and check a segment: the smallest use of the workspace.
//!
//! `cargo run --example map_info -- fixtures/movingai/Berlin_0_256.map 2`
//! (any `.png`, `.pgm`, ROS `.yaml` or Moving AI `.map`; the margin defaults to 2 cells).
use cnrrt::core::{Point, Validity};
use cnrrt::grid::{DEFAULT_MARGIN, io};
use std::error::Error;
use std::process::ExitCode;

fn run(path: &str, margin: f64) -> Result<(), Box<dyn Error>> {
    use std::io::Write;
    // Write through a handle so a closed pipe (`| head`) is an error we ignore, not a panic.
    let mut out = std::io::stdout().lock();
    let raw = io::load_map(path)?;
    let planning = raw.inflate(margin)?;
    writeln!(out, "{path}: {} x {} cells", raw.width(), raw.height()).ok();
    writeln!(
        out,
        "occupied: {:.4} raw, {:.4} with margin {margin}",
        raw.occupied_fraction(),
        planning.occupied_fraction()
    )
    .ok();
    // The first and last free cells in row-major order: can one see the other?
    let mut free = (0..planning.height())
        .flat_map(|r| (0..planning.width()).map(move |c| (r, c)))
        .filter(|&(r, c)| planning.get(r, c) == Some(false))
        .map(|(r, c)| Point::new(c as f64, r as f64));
    if let Some(a) = free.next() {
        let b = free.next_back().unwrap_or(a);
        let valid = planning.is_valid_segment(&a, &b);
        writeln!(
            out,
            "segment ({}, {}) -> ({}, {}) valid: {valid}",
            a.x, a.y, b.x, b.y
        )
        .ok();
    }
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else {
        eprintln!("usage: map_info MAP [MARGIN]");
        return ExitCode::from(2);
    };
    let margin = match args.get(1).map(|m| m.parse::<f64>()) {
        None => DEFAULT_MARGIN,
        Some(Ok(m)) => m,
        Some(Err(e)) => {
            eprintln!(
                "error: margin {:?}: {e}; expected a number of cells",
                args[1]
            );
            return ExitCode::from(2);
        }
    };
    match run(path, margin) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

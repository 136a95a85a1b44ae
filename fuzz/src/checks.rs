//! What each fuzz target checks, as plain functions of the input bytes: the fuzz targets call
//! them, and the facade's `tests/fuzz_replay.rs` replays the committed seeds and regression
//! inputs through them on stable Rust (this file is included there by path, so it uses only
//! the crates both have: cnrrt and arbitrary).
use arbitrary::{Arbitrary, Unstructured};
use cnrrt::Query;
use cnrrt::core::Point;
use cnrrt::grid::reference::is_valid_path_brute_force;
use cnrrt::grid::{Mask, OccupancyGrid, Regions, io};
use cnrrt::{Guidance, PlanOptions, PlannerKind, PreparedMap, SamplerOptions};

/// PNG and PGM bytes (the image parser behind `.png`, `.pgm` and masks): an error or a grid
/// whose size matches its cells, never a panic.
pub fn parse_image(bytes: &[u8]) {
    if let Ok(grid) = io::parse_image(bytes) {
        assert_eq!(grid.cells().len(), grid.width() * grid.height());
        assert!(grid.width() * grid.height() <= cnrrt::grid::MAX_CELLS);
    }
    let _ = Mask::parse_image(bytes);
}

/// Moving AI `.map` text: an error or a grid that formats and parses back to itself.
pub fn parse_movingai_map(bytes: &[u8]) {
    if let Ok(grid) = io::parse_movingai_map(bytes) {
        assert_eq!(grid.cells().len(), grid.width() * grid.height());
        let text = io::format_movingai_map(&grid);
        let back = io::parse_movingai_map(text.as_bytes()).expect("own output parses");
        assert_eq!(back, grid);
    }
}

/// Moving AI `.scen` text: an error or entries that format and parse back to as many.
pub fn parse_scen(bytes: &[u8]) {
    if let Ok(entries) = io::parse_scen(bytes) {
        let text = io::format_scen(&entries);
        let back = io::parse_scen(text.as_bytes()).expect("own output parses");
        assert_eq!(back.len(), entries.len());
    }
}

/// ROS `map_server` YAML: an error or metadata whose thresholds classify every pixel.
pub fn parse_ros_yaml(bytes: &[u8]) {
    if let Ok(info) = io::parse_ros_yaml(bytes) {
        for pixel in 0..=255u8 {
            let _ = info.is_occupied(pixel);
        }
    }
}

/// The input of [`plan_small_grid`], decoded from the fuzzer's bytes.
#[derive(Arbitrary, Debug)]
pub struct PlanInput {
    width: u8,
    height: u8,
    cells: Vec<u8>,
    margin: f64,
    start: (f64, f64),
    goal: (f64, f64),
    snap: bool,
    planner: u8,
    iterations: u16,
    step: f64,
    radius: f64,
    alpha: f64,
    seed: u64,
}

/// A plan call on an arbitrary small grid: arbitrary cells, margin, start, goal (NaN and
/// infinities included), planner, settings and mask. Whatever the input, the call returns a
/// typed error or a solution; a solution's path, when there is one, is valid under the
/// brute-force reference of the validity rule (docs/conventions.md), starts at the start and
/// ends at the goal; and LTA* finds a path exactly when the goal's cell is 4-connected to the
/// start's (the validity rule joins exactly those cells) for endpoints at cell centres.
pub fn plan_small_grid(bytes: &[u8]) {
    let Ok(input) = PlanInput::arbitrary_take_rest(Unstructured::new(bytes)) else {
        return;
    };
    let (w, h) = (
        usize::from(input.width % 20) + 1,
        usize::from(input.height % 20) + 1,
    );
    let bit = |i: usize| {
        input
            .cells
            .get(i / 8)
            .is_some_and(|b| b >> (i % 8) & 1 == 1)
    };
    let Ok(raw) = OccupancyGrid::from_fn(w, h, |r, c| bit(r * w + c)) else {
        return;
    };
    let point = |(x, y): (f64, f64)| {
        if input.snap && x.is_finite() && y.is_finite() {
            Point::new((x % 20.0).round(), (y % 20.0).round())
        } else {
            Point::new(x, y)
        }
    };
    let (start, goal) = (point(input.start), point(input.goal));
    let margin = if input.snap {
        input.margin.abs() % 2.0
    } else {
        input.margin
    };
    let Ok(map) = PreparedMap::new(raw, margin) else {
        return;
    };
    let kind = PlannerKind::ALL[usize::from(input.planner) % PlannerKind::ALL.len()];
    let mut config = kind.paper_config();
    config.max_iterations = usize::from(input.iterations % 300);
    config.step = input.step;
    config.radius = input.radius;
    let options = SamplerOptions {
        alpha_pred: input.alpha,
        ..SamplerOptions::default()
    };
    let mask = Mask::from_fn(w, h, |r, c| bit(r * w + c + 7)).ok();
    let guidance = mask.as_ref().map_or(Guidance::None, Guidance::Mask);
    let options = PlanOptions {
        config: Some(config),
        sampler: Some(options),
        ..PlanOptions::paper(input.seed)
    };
    let Ok(plan) = map.plan(kind, &Query::new(start, goal), guidance, &options) else {
        return;
    };
    let solution = plan.solution;
    if solution.is_success() {
        let path = &solution.path;
        assert_eq!(path.first(), Some(&start));
        assert_eq!(path.last(), Some(&goal));
        assert!(is_valid_path_brute_force(map.planning(), path), "{path:?}");
    } else {
        assert!(solution.path.is_empty());
    }
    if kind == PlannerKind::LtaStar && input.snap {
        let regions = Regions::new(map.planning());
        let cell = |p: &Point| (p.y as usize, p.x as usize);
        let reachable = regions.connected(cell(&start), cell(&goal));
        assert_eq!(solution.is_success(), reachable, "LTA* against the regions");
    }
}

//! A plan call on an arbitrary small grid: arbitrary cells, margin, start, goal (NaN and
//! infinities included), planner, settings and mask. Whatever the input, the call returns a
//! typed error or a solution; a solution's path, when there is one, is valid under the
//! brute-force reference of SPEC.md's rule, starts at the start and ends at the goal; and
//! LTA* finds a path whenever the goal's cell is 4-connected to the start's (SPEC's rule
//! joins exactly those cells) and both points are cell centres.
#![no_main]
use arbitrary::Arbitrary;
use cnrrt::{PlannerKind, Query, SamplerOptions, plan_with_options};
use cnrrt_core::Point;
use cnrrt_grid::{Mask, OccupancyGrid, Regions, reference::is_valid_path_brute_force};
use libfuzzer_sys::fuzz_target;

#[derive(Arbitrary, Debug)]
struct Input {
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

fuzz_target!(|input: Input| {
    let (w, h) = (usize::from(input.width % 20) + 1, usize::from(input.height % 20) + 1);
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
    let margin = if input.snap { input.margin.abs() % 2.0 } else { input.margin };
    let Ok(query) = Query::new(raw, margin, start, goal) else {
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
    let Ok(solution) = plan_with_options(
        kind,
        &query,
        mask.as_ref(),
        &options,
        &config,
        input.seed,
    ) else {
        return;
    };
    if solution.is_success() {
        let path = &solution.path;
        assert_eq!(path.first(), Some(&start));
        assert_eq!(path.last(), Some(&goal));
        assert!(is_valid_path_brute_force(&query.planning, path), "{path:?}");
    }
    if kind == PlannerKind::LtaStar && input.snap {
        let regions = Regions::new(&query.planning);
        let cell = |p: &Point| (p.y as usize, p.x as usize);
        if regions.connected(cell(&start), cell(&goal)) {
            assert!(solution.is_success(), "LTA* missed a reachable goal");
        }
    }
});

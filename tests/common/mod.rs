//! What the facade's integration tests share: a problem on a prepared map, and the fixtures.
#![allow(dead_code)] // each test file uses its own part
use cnrrt::Query;
use cnrrt::core::{Point, Problem, Solution};
use cnrrt::grid::generate::Scenario;
use cnrrt::grid::scenarios::load_scenarios;
use cnrrt::grid::{Mask, OccupancyGrid, io};
use cnrrt::{Guidance, PlanOptions, PlannerKind, PreparedMap, Profile};
use std::path::PathBuf;

/// A problem: its map prepared, the query, and the query checked on the map.
pub struct Case {
    pub map: PreparedMap,
    pub query: Query,
    pub problem: Problem,
}

impl Case {
    pub fn new(raw: OccupancyGrid, margin: f64, start: Point, goal: Point) -> Self {
        let map = PreparedMap::new(raw, margin).unwrap();
        let query = Query::new(start, goal);
        let problem = map.problem(&query).unwrap();
        Self {
            map,
            query,
            problem,
        }
    }

    pub fn planning(&self) -> &OccupancyGrid {
        self.map.planning()
    }

    /// `kind` with `guidance` and `options`; panics on an error (the tests' inputs are good).
    pub fn plan(
        &self,
        kind: PlannerKind,
        guidance: Guidance<'_>,
        options: &PlanOptions,
    ) -> Solution {
        let plan = self.map.plan(kind, &self.query, guidance, options);
        plan.unwrap_or_else(|e| panic!("{kind}: {e}")).solution
    }

    /// `kind` under `profile` with `seed`, guided by `mask` when given.
    pub fn with(
        &self,
        profile: Profile,
        kind: PlannerKind,
        mask: Option<&Mask>,
        seed: u64,
    ) -> Solution {
        let guidance = mask.map_or(Guidance::None, Guidance::Mask);
        self.plan(kind, guidance, &PlanOptions::with_profile(profile, seed))
    }

    /// `kind` under the paper profile with `seed`, guided by `mask` when given.
    pub fn paper(&self, kind: PlannerKind, mask: Option<&Mask>, seed: u64) -> Solution {
        self.with(Profile::Paper, kind, mask, seed)
    }

    /// The exact optimum (LTA*).
    pub fn optimum(&self) -> Solution {
        self.paper(PlannerKind::LtaStar, None, 0)
    }
}

/// The 18 fixture problems, by map file.
pub fn fixture_cases() -> Vec<(String, Case)> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fixtures/maps");
    let scenarios: Vec<Scenario> = load_scenarios(dir.join("scenarios.json")).unwrap();
    scenarios
        .into_iter()
        .map(|s| {
            let raw = io::load_map(dir.join(&s.map)).unwrap();
            let (start, goal) = (
                Point::new(s.start[0], s.start[1]),
                Point::new(s.goal[0], s.goal[1]),
            );
            (s.map, Case::new(raw, s.margin, start, goal))
        })
        .collect()
}

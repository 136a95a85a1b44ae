//! # cnrrt-lta
//!
//! Exact shortest paths that bend only at convex corners (the 3×3 rule of
//! docs/conventions.md) on an inflated occupancy grid, with the segment rule of the same page
//! for every edge:
//!
//! - [`VisibilityGraph`]: every corner plus start and goal, an edge wherever the segment is
//!   valid, and A* on it — the reference;
//! - [`lta_star`]: LTA* (Zafar et al., *Autonomous Robots* 2021) for one query, an A* that
//!   never builds the graph: a first pass expands nodes only toward locally tangent corners
//!   (the corner's obstacle cell lies inside the turn — the path wraps around it) to find a
//!   bound, an exact pass then searches every corner under that bound; both check an edge's
//!   visibility only when the search pops it;
//! - [`PreparedLta`]: a map prepared once for many queries — its corners, the corners'
//!   visibility graph and exact distances from a few landmark corners — answering each query
//!   by A* over the prepared graph with a landmark (ALT) heuristic.
//!
//! All three return the same length on every problem (tested on the fixture maps and
//! thousands of generated problems). The optimal path's intermediate waypoints are the
//! training labels of the learned planners ([`LtaSolution::waypoints`]).
//!
//! ```
//! use cnrrt_core::{Point, Problem};
//! use cnrrt_grid::OccupancyGrid;
//! use cnrrt_lta::{lta_star, PreparedLta, VisibilityGraph};
//! // A wall with a gap at the bottom.
//! let raw = OccupancyGrid::from_fn(30, 20, |r, c| (14..16).contains(&c) && r < 15).unwrap();
//! let grid = raw.inflate(1.0).unwrap();
//! let problem = Problem::new(Point::new(3.0, 3.0), Point::new(26.0, 3.0), grid.bounds()).unwrap();
//! let lta = lta_star(&grid, &problem).unwrap();
//! let full = VisibilityGraph::new(&grid, &problem).unwrap().shortest_path();
//! let prepared = PreparedLta::new(grid.clone()).search(&problem).unwrap();
//! assert!(lta.solution.is_success());
//! assert!((lta.solution.length - full.solution.length).abs() < 1e-9);
//! assert!((prepared.solution.length - full.solution.length).abs() < 1e-9);
//! assert_eq!(lta.solution.path.first(), Some(&problem.start));
//! ```
#![forbid(unsafe_code)]
#![deny(missing_docs)]

mod grid_path;
mod heuristic;
mod lta;
mod nodes;
mod path;
mod prepared;
mod queue;
mod reject;
mod solution;
mod turn;
mod visibility;

pub use lta::{lta_star, lta_star_with_corners};
pub use prepared::PreparedLta;
pub use solution::LtaSolution;
pub use visibility::VisibilityGraph;

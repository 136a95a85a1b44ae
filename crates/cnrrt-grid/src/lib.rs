//! # cnrrt-grid
//!
//! Occupancy grids in the conventions of the cnrrt workspace (docs/conventions.md):
//!
//! * [`OccupancyGrid`]: `height` rows × `width` columns, cell `(row, col)` the unit square
//!   centred at `(x = col, y = row)`; everything outside the map is occupied.
//! * [`OccupancyGrid::inflate`]: the safety margin `r_c` by an exact Euclidean distance
//!   transform.
//! * [`Validity`](cnrrt_core::Validity) for grids: a point is valid when its cell is free, a
//!   segment when every cell whose closed square it touches is free (an exact supercover).
//! * [`io`]: PNG/PGM images, ROS `map_server` YAML, Moving AI `.map` and `.scen` files.
//! * [`generate`] and [`families`]: the seeded benchmark maps (paper §4.1) and the map
//!   families unlike them, with their start–goal queries; [`scenarios`]: their scenario files.
//!
//! ```
//! use cnrrt_core::{Point, Validity};
//! use cnrrt_grid::OccupancyGrid;
//! let raw = OccupancyGrid::from_ascii(".....\n.....\n..#..\n.....\n.....").unwrap();
//! let planning = raw.inflate(1.0).unwrap();
//! assert_eq!(planning.occupied_count(), 5); // the obstacle and its 4 edge neighbours
//! assert!(!planning.is_valid_segment(&Point::new(0.0, 2.0), &Point::new(4.0, 2.0)));
//! assert!(planning.is_valid_segment(&Point::new(0.0, 0.0), &Point::new(4.0, 0.0)));
//! ```
#![forbid(unsafe_code)]
#![deny(missing_docs)]

mod error;
pub mod families;
pub mod generate;
mod grid;
mod inflate;
pub mod io;
mod mask;
mod octile;
mod reach;
pub mod reference;
pub mod scenarios;
mod segment;

pub use error::{GridError, MapError, MapErrorKind};
pub use grid::{MAX_CELLS, OccupancyGrid};
pub use inflate::{DEFAULT_MARGIN, inflate, squared_distance_transform};
pub use mask::Mask;
pub use octile::{OCTILE_DIAGONAL, OCTILE_STRAIGHT, grid_octile_field};
pub use reach::{Regions, UNREACHED, grid_step_field, grid_steps};
pub use segment::segment_cells;

//! # cnrrt-corners
//!
//! Convex corners of an inflated occupancy grid (paper §3.3, the 3×3 rule of
//! docs/conventions.md), the partition of those corners by a predicted mask into the three
//! sets Convex-Neural RRT* samples from (paper §3.6.1).
//!
//! ```
//! use cnrrt_corners::convex_corners;
//! use cnrrt_grid::OccupancyGrid;
//! let raw = OccupancyGrid::from_fn(8, 8, |r, c| (3..5).contains(&r) && (3..5).contains(&c)).unwrap();
//! let planning = raw.inflate(1.0).unwrap();
//! assert_eq!(convex_corners(&planning).len(), 8); // the inflated block is an octagon
//! ```
#![forbid(unsafe_code)]
#![deny(missing_docs)]

mod detect;
mod partition;

pub use detect::{Cell, convex_corners, convex_corners_into, is_convex_corner};
pub use partition::{ConvexHull, CornerPartition, partition_corners, partition_points};

//! # cnrrt-core
//!
//! The generic half of the cnrrt planning workspace: points, planning problems, the validity
//! trait every planner asks, the path metrics of the paper (length and smoothness), and the
//! [`Solution`] type every planner in the workspace returns.
//!
//! This crate knows nothing of grids, images or neural networks, so it plans on anything that
//! can answer two questions — *is this point valid?* and *is this segment valid?*
//!
//! ```
//! use cnrrt_core::{path_length, Point};
//! let path = [Point::new(0.0, 0.0), Point::new(3.0, 4.0)];
//! assert_eq!(path_length(&path), 5.0);
//! ```
#![forbid(unsafe_code)]
#![deny(missing_docs)]

mod config_error;
mod geometry;
mod index;
mod metrics;
mod rng;
mod rrt_star;
mod sampler;
mod smooth;
mod solution;
mod validity;

pub use config_error::ConfigError;
pub use geometry::{Bounds, Point, Problem, ProblemError};
pub use metrics::{mean_std, path_length, path_smoothness, wrap_angle};
pub use rng::SeededRng;
pub use rrt_star::{Control, EarlyStop, Progress, RrtStar, RrtStarConfig};
pub use sampler::{
    ConvexHybrid, CornerSets, Ellipse, Informed, Jitter, MAX_TRIES, Mixture, Neural,
    NeuralInformed, PointSet, Rescue, SampleContext, Sampler, Uniform,
};
pub use smooth::{reachable_prefix, shortcut_path, tighten_path};
pub use solution::{Solution, StopReason};
pub use validity::Validity;

/// The nalgebra version this crate is built on, re-exported so callers need not pin it.
pub use nalgebra;

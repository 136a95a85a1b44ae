//! # cnrrt
//!
//! The facade of the cnrrt workspace: re-exports the member crates under one roof.
//!
//! ```
//! use cnrrt::grid::OccupancyGrid;
//! use cnrrt::core::{Point, Validity};
//! let grid = OccupancyGrid::from_ascii("....\n.#..\n....").unwrap();
//! assert!(grid.is_valid_segment(&Point::new(0.0, 0.0), &Point::new(3.0, 0.0)));
//! ```
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub use cnrrt_core as core;
pub use cnrrt_corners as corners;
pub use cnrrt_grid as grid;
pub use cnrrt_lta as lta;

#[cfg(feature = "neural")]
pub use cnrrt_predict as predict;

#[cfg(feature = "neural")]
mod connect;
pub mod models;
pub mod picture;
mod plan;
mod planners;
mod prepared;
mod profile;
mod region;
#[cfg(feature = "neural")]
pub use cnrrt_predict::noise::Noise;
#[cfg(feature = "neural")]
pub use cnrrt_predict::{FramePolicy, MaskKind, Prediction, Predictor};
#[cfg(feature = "neural")]
pub use connect::{Connected, NeuralConnect, neural_connect};
#[cfg(feature = "neural")]
pub use models::load_predictor;
pub use plan::{Guidance, Plan, PlanOptions};
pub use planners::{PlanError, PlannerKind, Region, RescueRegion, SamplerOptions};
pub use prepared::{Preparation, PreparedMap, Query};
pub use profile::{ConfigOverrides, PracticalSettings, Profile, REFERENCE_DIAGONAL};
pub use region::{DEFAULT_CORNER_RADIUS, dilate_mask};

/// The README's Rust examples, compiled and run as doctests so the README stays true.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

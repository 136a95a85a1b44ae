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
#[cfg(feature = "neural")]
mod guided;
pub mod models;
pub mod picture;
mod planners;
mod profile;
#[cfg(feature = "neural")]
pub use connect::{Connected, NeuralConnect, neural_connect};
#[cfg(feature = "neural")]
pub use guided::{
    DEFAULT_CORNER_RADIUS, FramePolicy, GuidedOptions, MaskKind, Noise, Prediction, Predictor,
    connect_for, dilate_mask, load_predictor, plan_guided, plan_with_prediction,
    predict as predict_regions, predict_for, region_of,
};
pub use planners::{
    PlanError, PlannerKind, Query, RescueRegion, SamplerOptions, plan, plan_with_options,
};
pub use profile::{PracticalSettings, Profile, REFERENCE_DIAGONAL};

/// The README's Rust examples, compiled and run as doctests so the README stays true.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

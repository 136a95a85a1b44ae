//! The experiments of the `cnrrt-bench` command, one module each: each runs its planners and
//! writes its tables (and charts) under `docs/results/` with the command that regenerates
//! them, through [`crate::report`].
pub mod convergence;
pub mod frames;
pub mod gap;
pub mod guidance;
pub mod many_queries;
pub mod noise;
pub mod paper;
pub mod quality;
pub mod reliability;
pub mod scaling;
pub mod sensitivity;
pub mod stress;

/// What an experiment fails with: the first error of its files, model or planners.
pub type Failure = Box<dyn std::error::Error>;

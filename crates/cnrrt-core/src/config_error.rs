use crate::ProblemError;
use thiserror::Error;

/// A planner or sampler setting that makes no sense, or a query the planner cannot start.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ConfigError {
    /// A length parameter (step, radius, tolerance) that is not a finite positive number.
    #[error("{name} = {value} is invalid; expected a finite number > 0")]
    Positive {
        /// The parameter.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// A probability outside `[0, 1]` (or NaN).
    #[error("{name} = {value} is invalid; expected a probability in [0, 1]")]
    Probability {
        /// The parameter.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// A count that must be at least one.
    #[error("{name} = 0 is invalid; expected at least 1")]
    Zero {
        /// The parameter.
        name: &'static str,
    },
    /// A length that may be zero (a radius, a margin) but must be finite and not negative.
    #[error("{name} = {value} is invalid; expected a finite number >= 0")]
    NonNegative {
        /// The parameter.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// The early-stopping tolerance is negative or not finite.
    #[error("early-stop epsilon = {0} is invalid; expected a finite number >= 0")]
    Epsilon(f64),
    /// The start or goal is outside the bounds, not finite, or not valid.
    #[error(transparent)]
    Problem(#[from] ProblemError),
}

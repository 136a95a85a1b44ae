//! # cnrrt-dataset
//!
//! Training data for the learned planners (paper §3.6, §4.1): generated maps, valid and
//! reachable start–goal pairs, labels from the exact LTA* path, the input encoding the
//! network and the Rust predictor share, and an on-disk format NumPy reads directly.
//!
//! ```
//! use cnrrt_dataset::{DatasetOptions, build};
//! let opts = DatasetOptions { maps: 2, pairs_per_map: 2, ..DatasetOptions::default() };
//! let data = build(&opts, |_| {}).unwrap();
//! assert_eq!(data.samples.len(), 4);
//! assert_eq!(data.maps.len(), 2);
//! ```
#![forbid(unsafe_code)]
#![deny(missing_docs)]

mod build;
mod encoding;
pub mod npy;
#[cfg(feature = "progress")]
mod progress;

pub use build::{
    Dataset, DatasetError, DatasetOptions, MapKind, MapRecord, Sample, Split, build, write,
};
pub use encoding::{
    CHANNELS, ENDPOINT_RADIUS, OCTILE_WALK_CHANNELS, PATH_RADIUS, WALK_CHANNELS, WALK_SCALE,
    WAYPOINT_RADIUS, encode_input, encode_input_with_octile_walk, encode_input_with_walk,
    octile_walk_channel, path_mask, walk_channel, walk_channel_and_steps, waypoint_mask,
};
#[cfg(feature = "progress")]
pub use progress::progress_bar;

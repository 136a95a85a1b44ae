//! # cnrrt-predict
//!
//! The learned guidance at run time: loads the shipped ONNX U-Net once with
//! [tract](https://github.com/sonos/tract), runs it on a planning grid with a start and a goal,
//! and returns the two predicted regions as probabilities:
//!
//! - [`MaskKind::Waypoint`]: where the optimal path bends (Convex-Neural RRT*; paper §3.6);
//! - [`MaskKind::Path`]: where the optimal path runs (Neural RRT*, Neural Informed RRT*).
//!
//! Thresholding a region gives a [`Mask`](cnrrt_grid::Mask); the predicted convex corners are
//! the corners inside the waypoint mask (paper Fig. 4). [`noise`] perturbs them for the
//! robustness experiment (paper §4.5).
//!
//! The model contract: one float32 input `1×3×224×224` in the encoding of
//! [`cnrrt_dataset::encode_input`], or `1×4×224×224` in the walk encoding of
//! [`cnrrt_dataset::encode_input_with_walk`], or `1×5×224×224` in the octile walk encoding of
//! [`cnrrt_dataset::encode_input_with_octile_walk`] (the predictor reads which from the file), and
//! one float32 output `1×2×224×224` of probabilities. A model
//! whose file leaves height and width free (as `training/train.py` exports it) also runs on
//! larger frames. Maps of another size are fitted to the model by [`ModelFrame`] under a
//! [`FramePolicy`]: padding small maps, and for large ones either downscaling
//! ([`FramePolicy::Squash`], the default), running at the map's own resolution
//! ([`FramePolicy::Native`]), or choosing between the two by the map's size
//! ([`FramePolicy::BySize`]) or by what the query needs ([`FramePolicy::Detail`]: native
//! where its shortest walks are channelled or the obstacles are thin).
//!
//! ```no_run
//! use cnrrt_core::Point;
//! use cnrrt_grid::OccupancyGrid;
//! use cnrrt_predict::{MaskKind, Predictor};
//! let predictor = Predictor::load("fixtures/models/guidance.onnx")?;
//! let grid = OccupancyGrid::new(224, 224)?;
//! let p = predictor.predict(&grid, &Point::new(10.0, 10.0), &Point::new(200.0, 200.0))?;
//! let mask = p.mask(MaskKind::Waypoint, 0.5);
//! println!("{} cells predicted", mask.count());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![forbid(unsafe_code)]
#![deny(missing_docs)]

mod frame;
pub mod noise;
mod predictor;

pub use frame::{
    DETAIL_BAND, DETAIL_THIN, FRAME_STEP, FramePolicy, ModelFrame, obstacle_thickness,
};
pub use predictor::{MaskKind, PredictError, Prediction, Predictor};

/// The side of the square input and output the shipped model works at.
pub const MODEL_SIDE: usize = 224;
/// Input channels of the plain encoding (free, occupied, start/goal).
pub const INPUT_CHANNELS: usize = cnrrt_dataset::CHANNELS;
/// Input channels of the walk encoding (those three and the walk channel,
/// [`cnrrt_dataset::walk_channel`]); a model whose file declares four reads it.
pub const WALK_INPUT_CHANNELS: usize = cnrrt_dataset::WALK_CHANNELS;
/// Input channels of the octile walk encoding (those four and the octile walk channel,
/// [`cnrrt_dataset::octile_walk_channel`]); a model whose file declares five reads it.
pub const OCTILE_INPUT_CHANNELS: usize = cnrrt_dataset::OCTILE_WALK_CHANNELS;
/// Output channels: 0 = waypoint regions, 1 = path regions.
pub const OUTPUT_CHANNELS: usize = 2;

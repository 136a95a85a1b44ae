//! Loading the ONNX model with tract and running it.
use crate::frame::{FramePolicy, ModelFrame};
use crate::{
    INPUT_CHANNELS, MODEL_SIDE, OCTILE_INPUT_CHANNELS, OUTPUT_CHANNELS, WALK_INPUT_CHANNELS,
};
use cnrrt_core::Point;
use cnrrt_grid::{Mask, OccupancyGrid};
use std::collections::HashMap;
use std::path::Path;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use tract_onnx::prelude::*;
use tract_onnx::tract_hir::infer::Factoid;

/// Why a model could not be loaded or run. Every variant names the model.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PredictError {
    /// The file could not be read (missing, a directory, no permission).
    #[error(
        "cannot read model {name}: {source}; expected an ONNX file such as fixtures/models/guidance.onnx"
    )]
    Io {
        /// The model's path.
        name: String,
        /// What the OS said.
        #[source]
        source: std::io::Error,
    },
    /// The bytes are not an ONNX model tract can load.
    #[error(
        "model {name} is not a loadable ONNX model ({reason}); expected an ONNX file exported by training/train.py"
    )]
    NotOnnx {
        /// The model's path or name.
        name: String,
        /// tract's diagnosis.
        reason: String,
    },
    /// The model's input is not one `1×3×224×224` float tensor.
    #[error("model {name} takes {found}; expected one float32 input of shape 1x3x224x224")]
    InputShape {
        /// The model's path or name.
        name: String,
        /// What the model declares.
        found: String,
    },
    /// The model's input has the wrong number of channels.
    #[error(
        "model {name} takes {found} input channels; expected 3 (free, occupied, start/goal), 4 (those and the walk channel) or 5 (those and the octile walk channel)"
    )]
    InputChannels {
        /// The model's path or name.
        name: String,
        /// Declared channels.
        found: usize,
    },
    /// The model's output is not one `1×2×224×224` float tensor.
    #[error("model {name} produces {found}; expected one float32 output of shape 1x2x224x224")]
    OutputShape {
        /// The model's path or name.
        name: String,
        /// What the model produces.
        found: String,
    },
    /// The model's output has the wrong number of channels.
    #[error(
        "model {name} produces {found} output channels; expected 2 (waypoint regions, path regions)"
    )]
    OutputChannels {
        /// The model's path or name.
        name: String,
        /// Produced channels.
        found: usize,
    },
    /// The map is empty or a point is not finite.
    #[error("cannot predict for {0}; expected a non-empty map and finite start and goal")]
    Query(String),
    /// tract failed while running the model.
    #[error("model {name} failed to run: {reason}")]
    Inference {
        /// The model's path or name.
        name: String,
        /// tract's diagnosis.
        reason: String,
    },
}

/// Which predicted region.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MaskKind {
    /// Where the optimal path bends: output channel 0 (Convex-Neural RRT*).
    Waypoint,
    /// Where the optimal path runs: output channel 1 (Neural RRT*, Neural Informed RRT*).
    Path,
}

impl MaskKind {
    fn channel(self) -> usize {
        match self {
            MaskKind::Waypoint => 0,
            MaskKind::Path => 1,
        }
    }
}

/// The two predicted regions of one query, as probabilities at the map's size.
#[derive(Clone, Debug, PartialEq)]
pub struct Prediction {
    width: usize,
    height: usize,
    channels: [Vec<f32>; OUTPUT_CHANNELS],
    frame: Option<ModelFrame>,
    /// Time spent encoding, running the model and mapping the result back.
    pub elapsed: Duration,
}

impl Prediction {
    /// Builds a prediction from probabilities (row-major, `width × height` each), e.g. to
    /// test a planner with a hand-made region.
    ///
    /// ```
    /// use cnrrt_predict::{MaskKind, Prediction};
    /// let p = Prediction::from_probabilities(2, 1, vec![0.9, 0.1], vec![0.2, 0.7]).unwrap();
    /// assert_eq!(p.mask(MaskKind::Waypoint, 0.5).get(0, 0), Some(true));
    /// assert_eq!(p.mask(MaskKind::Path, 0.5).get(0, 0), Some(false));
    /// ```
    pub fn from_probabilities(
        width: usize,
        height: usize,
        waypoint: Vec<f32>,
        path: Vec<f32>,
    ) -> Option<Self> {
        let n = width.checked_mul(height)?;
        (waypoint.len() == n && path.len() == n).then_some(Self {
            width,
            height,
            channels: [waypoint, path],
            frame: None,
            elapsed: Duration::ZERO,
        })
    }

    /// The frame the network ran on ([`Predictor::frame_for`]); `None` for a prediction
    /// made with [`Self::from_probabilities`].
    pub fn frame(&self) -> Option<&ModelFrame> {
        self.frame.as_ref()
    }

    /// Map columns.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Map rows.
    pub fn height(&self) -> usize {
        self.height
    }

    /// The probabilities of one region, row-major.
    pub fn probabilities(&self, kind: MaskKind) -> &[f32] {
        &self.channels[kind.channel()]
    }

    /// The cells whose probability is at least `threshold` (the paper states no threshold; the
    /// planners use 0.5, docs/decisions.md).
    pub fn mask(&self, kind: MaskKind, threshold: f32) -> Mask {
        let cells = self
            .probabilities(kind)
            .iter()
            .map(|&p| p >= threshold)
            .collect();
        Mask::from_values(self.width, self.height, cells).expect("sizes match by construction")
    }
}

/// A runnable plan per frame size `(width, height)`.
type Plans = HashMap<(usize, usize), Arc<TypedRunnableModel>>;

/// A loaded, optimised model; cheap to share across threads (`Send + Sync`, runs take `&self`,
/// clones share the model and its plans).
///
/// The plan for the 224 × 224 frame is optimised at load and run once on an empty map, so the
/// first query in a process costs about what later ones do (that one-time work is part of
/// [`Predictor::load_time`]). Plans for larger frames ([`FramePolicy::Native`]) are optimised
/// on first use and kept.
#[derive(Clone, Debug)]
pub struct Predictor {
    model: Arc<InferenceModel>,
    plans: Arc<Mutex<Plans>>,
    any_size: bool,
    channels: usize,
    policy: FramePolicy,
    octile_gate: u8,
    name: String,
    load_time: Duration,
}

impl Predictor {
    /// Loads and optimises the ONNX model at `path`, checking the input and output shapes.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, PredictError> {
        let path = path.as_ref();
        let name = path.display().to_string();
        let bytes = std::fs::read(path).map_err(|source| PredictError::Io {
            name: name.clone(),
            source,
        })?;
        Self::from_bytes(&bytes, &name)
    }

    /// Loads a model from memory; `name` appears in errors.
    pub fn from_bytes(bytes: &[u8], name: &str) -> Result<Self, PredictError> {
        let started = Instant::now();
        let name = name.to_string();
        let not_onnx = |e: TractError| PredictError::NotOnnx {
            name: name.clone(),
            reason: first_line(&e),
        };
        let model = tract_onnx::onnx()
            .model_for_read(&mut &bytes[..])
            .map_err(not_onnx)?;
        let (any_size, channels) = check_declared_input(&model, &name)?;
        let plan = optimise(&model, channels, MODEL_SIDE, MODEL_SIDE, &name)?;
        let mut plans = HashMap::new();
        plans.insert((MODEL_SIDE, MODEL_SIDE), plan);
        let predictor = Self {
            model: Arc::new(model),
            plans: Arc::new(Mutex::new(plans)),
            any_size,
            channels,
            policy: FramePolicy::default(),
            octile_gate: 0,
            name,
            load_time: Duration::ZERO,
        };
        // The warm-up run: a process's first run pays one-time costs (tract's kernel choice,
        // first-touch memory), which belong to loading, not to the first query.
        let empty = vec![0.0; channels * MODEL_SIDE * MODEL_SIDE];
        predictor.run_frame(&empty, MODEL_SIDE, MODEL_SIDE)?;
        Ok(Self {
            load_time: started.elapsed(),
            ..predictor
        })
    }

    /// The same model with another frame policy for maps larger than 224 (plans are shared).
    /// A model whose file fixes its input at 224 × 224 always squashes.
    ///
    /// ```no_run
    /// use cnrrt_predict::{FramePolicy, Predictor};
    /// let squashing = Predictor::load("fixtures/models/guidance.onnx")?
    ///     .with_frame_policy(FramePolicy::Squash);
    /// assert_eq!(squashing.frame_policy(), FramePolicy::Squash);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn with_frame_policy(self, policy: FramePolicy) -> Self {
        Self { policy, ..self }
    }

    /// The same model with its waypoint region gated by the octile walk: the waypoint
    /// probability is 0 wherever the query's octile walk channel
    /// ([`cnrrt_dataset::octile_walk_channel`]) is below `min_byte`, so corners far off every
    /// cheap 8-connected route are not predicted. 0, the default, gates nothing; 128 drops
    /// the cells a walk through must detour by more than 16 steps. The path region is not
    /// gated. An experiment's option (docs/decisions.md, "Gating the region by the octile
    /// walk"): the channel costs about four times the 4-connected walk.
    ///
    /// ```no_run
    /// use cnrrt_core::Point;
    /// use cnrrt_grid::OccupancyGrid;
    /// use cnrrt_predict::{MaskKind, Predictor};
    /// let gated = Predictor::load("fixtures/models/guidance.onnx")?.with_octile_gate(128);
    /// let grid = OccupancyGrid::new(224, 224)?;
    /// let p = gated.predict(&grid, &Point::new(10.0, 10.0), &Point::new(200.0, 10.0))?;
    /// assert_eq!(p.probabilities(MaskKind::Waypoint)[200 * 224 + 10], 0.0); // far off the route
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn with_octile_gate(self, min_byte: u8) -> Self {
        Self {
            octile_gate: min_byte,
            ..self
        }
    }

    /// The octile walk byte below which the waypoint region is cleared (0: no gate).
    pub fn octile_gate(&self) -> u8 {
        self.octile_gate
    }

    /// The policy that frames maps larger than 224 (squash for a fixed-size model).
    pub fn frame_policy(&self) -> FramePolicy {
        if self.any_size {
            self.policy
        } else {
            FramePolicy::Squash
        }
    }

    /// Whether the model's file leaves its input's height and width free, so it can run on
    /// frames other than 224 × 224.
    pub fn runs_any_size(&self) -> bool {
        self.any_size
    }

    /// The input channels the model reads: 3 ([`cnrrt_dataset::encode_input`]), 4, the walk
    /// encoding ([`cnrrt_dataset::encode_input_with_walk`]) or 5, the octile walk encoding
    /// ([`cnrrt_dataset::encode_input_with_octile_walk`]); chosen from the file's input.
    ///
    /// ```no_run
    /// use cnrrt_predict::{Predictor, WALK_INPUT_CHANNELS};
    /// // The shipped model reads the walk channel.
    /// let predictor = Predictor::load("fixtures/models/guidance.onnx")?;
    /// assert_eq!(predictor.input_channels(), WALK_INPUT_CHANNELS);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn input_channels(&self) -> usize {
        self.channels
    }

    /// The model's path or name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// How long loading, optimising and the warm-up run took.
    pub fn load_time(&self) -> Duration {
        self.load_time
    }

    /// The frame a `width × height` map is predicted in before a query is known
    /// ([`FramePolicy::Detail`] decides per query: [`Self::frame_for`]).
    pub fn frame(&self, width: usize, height: usize) -> ModelFrame {
        ModelFrame::with_policy(width, height, self.frame_policy())
    }

    /// The frame [`Self::predict`] runs the query from `start` to `goal` on `grid` in
    /// ([`ModelFrame::for_query`] under [`Self::frame_policy`]).
    pub fn frame_for(&self, grid: &OccupancyGrid, start: &Point, goal: &Point) -> ModelFrame {
        ModelFrame::for_query(grid, start, goal, self.frame_policy())
    }

    /// Predicts both regions for a query on `grid` (the planning grid: inflated by the
    /// margin), fitting the map to the model by its [`ModelFrame`].
    pub fn predict(
        &self,
        grid: &OccupancyGrid,
        start: &Point,
        goal: &Point,
    ) -> Result<Prediction, PredictError> {
        let started = Instant::now();
        if !(start.x.is_finite() && start.y.is_finite() && goal.x.is_finite() && goal.y.is_finite())
        {
            return Err(PredictError::Query(format!(
                "start {start:?} and goal {goal:?}"
            )));
        }
        let policy = self.frame_policy();
        let (w, h) = (grid.width(), grid.height());
        let large = w.max(h) > MODEL_SIDE;
        // The walk channel, on the planning grid at its own resolution, when the model reads
        // it or the policy decides by it: computed once for both.
        let by_content = large && matches!(policy, FramePolicy::Detail { .. });
        let reads_walk = self.channels >= WALK_INPUT_CHANNELS;
        let walk = (reads_walk || by_content)
            .then(|| cnrrt_dataset::walk_channel_and_steps(grid, start, goal));
        let frame = match &walk {
            Some((channel, steps)) if by_content => {
                let thickness = (policy.needs_thickness())
                    .then(|| crate::frame::obstacle_thickness(grid))
                    .flatten();
                ModelFrame::for_content(w, h, policy, channel, *steps, thickness)
            }
            _ => ModelFrame::with_policy(w, h, policy),
        };
        let model_grid = frame.grid(grid);
        let mut input =
            cnrrt_dataset::encode_input(&model_grid, &frame.to_model(start), &frame.to_model(goal));
        if let (true, Some((channel, _))) = (reads_walk, &walk) {
            // Pooled into the frame: on a 224 map this is `encode_input_with_walk` exactly,
            // and on a larger one the walk keeps the narrow passages that squashing closes.
            let pooled = frame.to_frame_max(channel);
            input.extend(pooled.into_iter().map(|q| f32::from(q) / 255.0));
        }
        let octile = (self.channels == OCTILE_INPUT_CHANNELS || self.octile_gate > 0)
            .then(|| cnrrt_dataset::octile_walk_channel(grid, start, goal));
        if let (true, Some(octile)) = (self.channels == OCTILE_INPUT_CHANNELS, &octile) {
            // Likewise `encode_input_with_octile_walk` on a 224 map.
            let pooled = frame.to_frame_max(octile);
            input.extend(pooled.into_iter().map(|q| f32::from(q) / 255.0));
        }
        let (fw, fh) = (frame.frame_width(), frame.frame_height());
        let output = self.run_frame(&input, fw, fh)?;
        let side = fw * fh;
        let mut channels = [
            frame.to_map(&output[..side]),
            frame.to_map(&output[side..2 * side]),
        ];
        if let (true, Some(octile)) = (self.octile_gate > 0, &octile) {
            for (p, &q) in channels[0].iter_mut().zip(octile) {
                if q < self.octile_gate {
                    *p = 0.0;
                }
            }
        }
        Ok(Prediction {
            width: grid.width(),
            height: grid.height(),
            channels,
            frame: Some(frame),
            elapsed: started.elapsed(),
        })
    }

    /// Runs the model on an encoded input (`C × 224 × 224`, channel-major, as
    /// [`cnrrt_dataset::encode_input`] makes it for `C` = 3, or
    /// [`cnrrt_dataset::encode_input_with_walk`] for `C` = 4, or
    /// [`cnrrt_dataset::encode_input_with_octile_walk`] for `C` = 5: see [`Self::input_channels`]);
    /// returns `2 × 224 × 224` probabilities.
    pub fn run_encoded(&self, input: &[f32]) -> Result<Vec<f32>, PredictError> {
        self.run_frame(input, MODEL_SIDE, MODEL_SIDE)
    }

    /// Runs the model on an encoded `3 × height × width` frame (channel-major); returns
    /// `2 × height × width` probabilities. Sizes other than 224 × 224 need a model that
    /// [runs any size](Self::runs_any_size), with sides that are multiples of [`crate::FRAME_STEP`].
    pub fn run_frame(
        &self,
        input: &[f32],
        width: usize,
        height: usize,
    ) -> Result<Vec<f32>, PredictError> {
        let failed = |e: TractError| PredictError::Inference {
            name: self.name.clone(),
            reason: first_line(&e),
        };
        let plan = self.plan(width, height)?;
        let tensor =
            Tensor::from_shape(&[1, self.channels, height, width], input).map_err(failed)?;
        let outputs = plan.run(tvec!(tensor.into())).map_err(failed)?;
        let view = outputs[0].to_plain_array_view::<f32>().map_err(failed)?;
        Ok(view.iter().copied().collect())
    }

    /// The plan for a frame size, optimised on first use.
    fn plan(&self, width: usize, height: usize) -> Result<Arc<TypedRunnableModel>, PredictError> {
        // A poisoned lock only means another thread panicked while inserting: the map is
        // still consistent (insertions are whole), so carry on with it.
        let cached = self
            .plans
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .get(&(width, height))
            .cloned();
        if let Some(plan) = cached {
            return Ok(plan);
        }
        let plan = optimise(&self.model, self.channels, width, height, &self.name)?;
        self.plans
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .insert((width, height), plan.clone());
        Ok(plan)
    }
}

/// `model` optimised for a `1 × channels × height × width` input, its output checked.
fn optimise(
    model: &InferenceModel,
    channels: usize,
    width: usize,
    height: usize,
    name: &str,
) -> Result<Arc<TypedRunnableModel>, PredictError> {
    let input = f32::fact([1, channels, height, width]);
    let typed = model
        .clone()
        .with_input_fact(0, input.into())
        .and_then(|m| m.into_optimized())
        .map_err(|e| PredictError::InputShape {
            name: name.to_string(),
            found: format!(
                "an input tract cannot run at 1x{channels}x{height}x{width} ({})",
                first_line(&e)
            ),
        })?;
    check_output(&typed, width, height, name)?;
    typed.into_runnable().map_err(|e| PredictError::NotOnnx {
        name: name.to_string(),
        reason: first_line(&e),
    })
}

fn first_line(e: &TractError) -> String {
    // tract's error chains are long; the outermost cause and the root are what a user needs.
    let root = e.root_cause().to_string();
    let top = e.to_string();
    if root == top {
        top
    } else {
        format!("{top}: {root}")
    }
}

/// Checks what the file declares before tract is asked to run it at 1×C×224×224, so a wrong
/// model gets a specific error rather than a failure deep in the optimiser. Returns whether
/// height and width are left free (the model runs on any frame size), and the input channels:
/// 3 (the plain encoding, also when the file leaves them free), 4 (with the walk channel) or
/// 5 (and the octile walk channel).
fn check_declared_input(model: &InferenceModel, name: &str) -> Result<(bool, usize), PredictError> {
    if model.inputs.len() != 1 {
        return Err(PredictError::InputShape {
            name: name.to_string(),
            found: format!("{} inputs", model.inputs.len()),
        });
    }
    let fact = model.input_fact(0).map_err(|e| PredictError::NotOnnx {
        name: name.to_string(),
        reason: first_line(&e),
    })?;
    if let Some(dt) = fact.datum_type.concretize()
        && dt != f32::datum_type()
    {
        {
            return Err(PredictError::InputShape {
                name: name.to_string(),
                found: format!("a {dt:?} input"),
            });
        }
    }
    let dims: Vec<Option<i64>> = fact
        .shape
        .dims()
        .map(|d| d.concretize().and_then(|d| d.to_i64().ok()))
        .collect();
    let shown = || {
        dims.iter()
            .map(|d| d.map_or("?".to_string(), |v| v.to_string()))
            .collect::<Vec<_>>()
            .join("x")
    };
    if fact.shape.rank().concretize().is_some() && dims.len() != 4 {
        return Err(PredictError::InputShape {
            name: name.to_string(),
            found: format!("an input of shape {}", shown()),
        });
    }
    let channels = match dims.get(1) {
        Some(Some(c)) if *c == WALK_INPUT_CHANNELS as i64 => WALK_INPUT_CHANNELS,
        Some(Some(c)) if *c == OCTILE_INPUT_CHANNELS as i64 => OCTILE_INPUT_CHANNELS,
        _ => INPUT_CHANNELS,
    };
    if let Some(Some(c)) = dims.get(1)
        && *c != channels as i64
    {
        {
            return Err(PredictError::InputChannels {
                name: name.to_string(),
                found: *c as usize,
            });
        }
    }
    let expected = [1, channels as i64, MODEL_SIDE as i64, MODEL_SIDE as i64];
    for (d, e) in dims.iter().zip(expected) {
        if let Some(v) = d
            && *v != e
        {
            {
                return Err(PredictError::InputShape {
                    name: name.to_string(),
                    found: format!("an input of shape {}", shown()),
                });
            }
        }
    }
    Ok((
        dims.len() == 4 && dims[2].is_none() && dims[3].is_none(),
        channels,
    ))
}

fn check_output(
    model: &TypedModel,
    width: usize,
    height: usize,
    name: &str,
) -> Result<(), PredictError> {
    let wrong = |found: String| PredictError::OutputShape {
        name: name.to_string(),
        found,
    };
    if model.outputs.len() != 1 {
        return Err(wrong(format!("{} outputs", model.outputs.len())));
    }
    let fact = model.output_fact(0).map_err(|e| wrong(first_line(&e)))?;
    if fact.datum_type != f32::datum_type() {
        return Err(wrong(format!("a {:?} output", fact.datum_type)));
    }
    let Some(shape) = fact.shape.as_concrete() else {
        return Err(wrong(format!(
            "an output of symbolic shape {:?}",
            fact.shape
        )));
    };
    if shape.len() == 4 && shape[1] != OUTPUT_CHANNELS {
        return Err(PredictError::OutputChannels {
            name: name.to_string(),
            found: shape[1],
        });
    }
    if shape != [1, OUTPUT_CHANNELS, height, width] {
        let dims: Vec<String> = shape.iter().map(|d| d.to_string()).collect();
        return Err(wrong(format!("an output of shape {}", dims.join("x"))));
    }
    Ok(())
}

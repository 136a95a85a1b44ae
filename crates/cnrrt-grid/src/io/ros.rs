use super::image_file::{decode_grey, encode_pgm};
use super::{read_bytes, write_bytes};
use crate::{MapError, MapErrorKind, OccupancyGrid};
use std::path::{Path, PathBuf};

/// How a ROS `map_server` image is read (`mode` in the YAML; `trinary` when absent).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RosMode {
    /// Occupied above `occupied_thresh`, free below `free_thresh`, unknown between.
    Trinary,
    /// As trinary; the graded costs between the thresholds count as occupied here.
    Scale,
    /// The pixel value is the occupancy in percent (0–100); other values are unknown.
    Raw,
}

/// The fields of a ROS `map_server` YAML file.
#[derive(Debug, Clone, PartialEq)]
pub struct RosMapInfo {
    /// The image file, relative to the YAML's folder unless absolute.
    pub image: PathBuf,
    /// Metres per cell.
    pub resolution: f64,
    /// Pose `[x, y, yaw]` of the lower-left pixel in the world frame.
    pub origin: [f64; 3],
    /// Occupancy probability above which a cell is occupied.
    pub occupied_thresh: f64,
    /// Occupancy probability below which a cell is free.
    pub free_thresh: f64,
    /// Whether white means occupied.
    pub negate: bool,
    /// How pixel values are read.
    pub mode: RosMode,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct RawYaml {
    image: String,
    resolution: f64,
    origin: Vec<f64>,
    occupied_thresh: f64,
    free_thresh: f64,
    negate: Flag,
    mode: Option<RosMode>,
}

#[derive(serde::Deserialize)]
#[serde(untagged)]
enum Flag {
    Int(i64),
    Bool(bool),
}

fn field(field: &'static str, message: impl Into<String>) -> MapErrorKind {
    MapErrorKind::Field {
        field,
        message: message.into(),
    }
}

/// Parses the YAML of a ROS `map_server` map (not its image).
///
/// ```
/// use cnrrt_grid::io::parse_ros_yaml;
/// let y = b"image: m.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
/// assert_eq!(parse_ros_yaml(y).unwrap().resolution, 0.05);
/// assert!(parse_ros_yaml(b"image: m.pgm\n").is_err()); // resolution and the rest missing
/// ```
pub fn parse_ros_yaml(bytes: &[u8]) -> Result<RosMapInfo, MapErrorKind> {
    let raw: RawYaml = serde_norway::from_slice(bytes).map_err(|e| {
        let line = e.location().map_or(0, |l| l.line());
        MapErrorKind::Syntax { line, message: format!("{e}; expected map_server fields image, resolution, origin, negate, occupied_thresh, free_thresh") }
    })?;
    if !(raw.resolution.is_finite() && raw.resolution > 0.0) {
        return Err(field(
            "resolution",
            format!("{}; expected a positive number", raw.resolution),
        ));
    }
    let origin: [f64; 3] = match raw.origin.as_slice() {
        [x, y, yaw] if x.is_finite() && y.is_finite() && yaw.is_finite() => [*x, *y, *yaw],
        other => {
            return Err(field(
                "origin",
                format!("{other:?}; expected [x, y, yaw] of finite numbers"),
            ));
        }
    };
    for (name, t) in [
        ("occupied_thresh", raw.occupied_thresh),
        ("free_thresh", raw.free_thresh),
    ] {
        if !(0.0..=1.0).contains(&t) {
            return Err(field(
                name,
                format!("{t}; expected a probability in [0, 1]"),
            ));
        }
    }
    if raw.free_thresh > raw.occupied_thresh {
        return Err(field(
            "free_thresh",
            format!(
                "{} exceeds occupied_thresh {}",
                raw.free_thresh, raw.occupied_thresh
            ),
        ));
    }
    let negate = match raw.negate {
        Flag::Int(0) | Flag::Bool(false) => false,
        Flag::Int(1) | Flag::Bool(true) => true,
        Flag::Int(v) => return Err(field("negate", format!("{v}; expected 0 or 1"))),
    };
    if raw.image.trim().is_empty() {
        return Err(field("image", "empty; expected the image file name"));
    }
    Ok(RosMapInfo {
        image: PathBuf::from(raw.image),
        resolution: raw.resolution,
        origin,
        occupied_thresh: raw.occupied_thresh,
        free_thresh: raw.free_thresh,
        negate,
        mode: raw.mode.unwrap_or(RosMode::Trinary),
    })
}

impl RosMapInfo {
    /// Whether a grey pixel value is occupied; unknown counts as occupied
    /// (docs/conventions.md "File formats").
    pub fn is_occupied(&self, pixel: u8) -> bool {
        let occupancy = match self.mode {
            RosMode::Raw => {
                if pixel > 100 {
                    return true;
                }
                f64::from(pixel) / 100.0
            }
            RosMode::Trinary | RosMode::Scale => {
                let p = f64::from(pixel);
                if self.negate {
                    p / 255.0
                } else {
                    (255.0 - p) / 255.0
                }
            }
        };
        // free strictly below free_thresh; occupied above occupied_thresh; unknown between
        occupancy >= self.free_thresh
    }
}

/// A ROS `map_server` map: the grid and where it sits in the world.
#[derive(Debug, Clone, PartialEq)]
pub struct RosMap {
    /// The occupancy grid, row 0 at the top of the image.
    pub grid: OccupancyGrid,
    /// Metres per cell.
    pub resolution: f64,
    /// Pose `[x, y, yaw]` of the lower-left pixel.
    pub origin: [f64; 3],
}

impl RosMap {
    /// A map with resolution 1 m and origin 0.
    pub fn new(grid: OccupancyGrid) -> Self {
        Self {
            grid,
            resolution: 1.0,
            origin: [0.0; 3],
        }
    }
}

/// Loads a ROS `map_server` map: the YAML and the image it names (relative to the YAML's
/// folder). Unknown cells count as occupied.
pub fn load_ros_map(path: impl AsRef<Path>) -> Result<RosMap, MapError> {
    let path = path.as_ref();
    let bytes = read_bytes(path)?;
    let info = parse_ros_yaml(&bytes).map_err(|k| MapError::new(path, k))?;
    let image_path = if info.image.is_absolute() {
        info.image.clone()
    } else {
        path.parent().unwrap_or(Path::new(".")).join(&info.image)
    };
    let nested = |e: MapError| MapError::new(path, MapErrorKind::Referenced(Box::new(e)));
    let image_bytes = read_bytes(&image_path).map_err(nested)?;
    let grey = decode_grey(&image_bytes).map_err(|k| nested(MapError::new(&image_path, k)))?;
    let cells = grey.as_raw().iter().map(|&p| info.is_occupied(p)).collect();
    let grid = OccupancyGrid::from_cells(grey.width() as usize, grey.height() as usize, cells)
        .map_err(|e| MapError::new(path, e.into()))?;
    Ok(RosMap {
        grid,
        resolution: info.resolution,
        origin: info.origin,
    })
}

/// Writes a ROS map: the YAML at `path` and a PGM image beside it with the same stem
/// (occupied 0, free 254; trinary thresholds 0.65 / 0.196, as `map_saver` writes).
pub fn save_ros_map(map: &RosMap, path: impl AsRef<Path>) -> Result<(), MapError> {
    let path = path.as_ref();
    let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("map");
    let image_name = format!("{stem}.pgm");
    let image_path = path.with_file_name(&image_name);
    write_bytes(&image_path, &encode_pgm(&map.grid, 254))?;
    let [x, y, yaw] = map.origin;
    let yaml = format!(
        "image: {image_name}\nresolution: {}\norigin: [{x:?}, {y:?}, {yaw:?}]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n",
        map.resolution
    );
    write_bytes(path, yaml.as_bytes())
}

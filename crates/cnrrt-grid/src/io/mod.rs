//! Map files: PNG/PGM images, ROS `map_server` YAML + image, Moving AI `.map` and `.scen`.
//!
//! Every reader has a byte-level parser (`parse_*`, for maps that do not come from a file) and
//! a file-level loader that names the file in its errors. No input makes a parser panic: this
//! is property-tested with arbitrary bytes.
//!
//! ```
//! use cnrrt_grid::{io, OccupancyGrid};
//! let grid = OccupancyGrid::from_ascii("..#\n...").unwrap();
//! let dir = std::env::temp_dir().join("cnrrt-io-doc");
//! std::fs::create_dir_all(&dir).unwrap();
//! for name in ["m.png", "m.pgm", "m.map", "m.yaml"] {
//!     let path = dir.join(name);
//!     io::save_map(&grid, &path).unwrap();
//!     assert_eq!(io::load_map(&path).unwrap(), grid);
//! }
//! ```
pub(crate) mod image_file;
mod movingai;
mod ros;

pub use image_file::{encode_png, load_image, parse_image, save_pgm, save_png};
pub use movingai::{
    ScenarioEntry, format_movingai_map, format_scen, load_movingai_map, load_scen,
    parse_movingai_map, parse_scen, save_movingai_map, save_scen,
};
pub use ros::{RosMap, RosMapInfo, RosMode, load_ros_map, parse_ros_yaml, save_ros_map};

use crate::{MapError, MapErrorKind, OccupancyGrid};
use std::path::Path;

/// Reads a whole file, refusing empty ones.
pub(crate) fn read_bytes(path: &Path) -> Result<Vec<u8>, MapError> {
    let bytes = std::fs::read(path).map_err(|source| {
        MapError::new(
            path,
            MapErrorKind::Io {
                action: "read",
                source,
            },
        )
    })?;
    if bytes.is_empty() {
        return Err(MapError::new(path, MapErrorKind::EmptyFile));
    }
    Ok(bytes)
}

pub(crate) fn write_bytes(path: &Path, bytes: &[u8]) -> Result<(), MapError> {
    std::fs::write(path, bytes).map_err(|source| {
        MapError::new(
            path,
            MapErrorKind::Io {
                action: "write",
                source,
            },
        )
    })
}

fn extension(path: &Path) -> String {
    path.extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase()
}

/// Loads a map by its extension: `.png`/`.pgm`/`.pnm` images (dark pixels, value < 128,
/// are occupied), `.yaml`/`.yml` ROS `map_server` maps, `.map` Moving AI maps.
pub fn load_map(path: impl AsRef<Path>) -> Result<OccupancyGrid, MapError> {
    let path = path.as_ref();
    if path.is_dir() {
        // Before the extension: a folder named `maps` should not read as an unknown format.
        let source = std::io::Error::new(
            std::io::ErrorKind::IsADirectory,
            "is a directory; expected a map file",
        );
        return Err(MapError::new(
            path,
            MapErrorKind::Io {
                action: "read",
                source,
            },
        ));
    }
    match extension(path).as_str() {
        "png" | "pgm" | "pnm" | "pbm" | "ppm" => load_image(path),
        "yaml" | "yml" => load_ros_map(path).map(|m| m.grid),
        "map" => load_movingai_map(path),
        other => Err(MapError::new(
            path,
            MapErrorKind::UnknownFormat {
                extension: other.to_string(),
            },
        )),
    }
}

/// Saves a map in the format its extension names (`.png`, `.pgm`, `.map`, or `.yaml` with a
/// `.pgm` image beside it, resolution 1 and origin 0).
pub fn save_map(grid: &OccupancyGrid, path: impl AsRef<Path>) -> Result<(), MapError> {
    let path = path.as_ref();
    match extension(path).as_str() {
        "png" => save_png(grid, path),
        "pgm" | "pnm" => save_pgm(grid, path),
        "map" => save_movingai_map(grid, path),
        "yaml" | "yml" => save_ros_map(&RosMap::new(grid.clone()), path),
        other => Err(MapError::new(
            path,
            MapErrorKind::UnknownFormat {
                extension: other.to_string(),
            },
        )),
    }
}

use std::path::PathBuf;
use thiserror::Error;

/// A grid that cannot be built or transformed as asked.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum GridError {
    /// Width or height is zero: a map needs at least one cell.
    #[error("grid size {width}x{height} is empty; expected at least 1x1")]
    Empty {
        /// Columns asked for.
        width: usize,
        /// Rows asked for.
        height: usize,
    },
    /// More cells than [`crate::MAX_CELLS`]: downsample the map or split it.
    #[error("grid size {width}x{height} exceeds the limit of {max} cells")]
    TooLarge {
        /// Columns asked for.
        width: usize,
        /// Rows asked for.
        height: usize,
        /// The limit, [`crate::MAX_CELLS`].
        max: usize,
    },
    /// The cell buffer does not hold `width × height` values.
    #[error("grid {width}x{height} needs {expected} cells but {got} were given")]
    CellCount {
        /// Columns.
        width: usize,
        /// Rows.
        height: usize,
        /// `width × height`.
        expected: usize,
        /// The buffer's length.
        got: usize,
    },
    /// The ASCII picture has ragged rows or an unknown character.
    #[error("ASCII grid line {line}: {message}")]
    Ascii {
        /// 1-based line.
        line: usize,
        /// What was wrong.
        message: String,
    },
    /// The safety margin is NaN, infinite or negative: pass a finite `r_c ≥ 0` (cells).
    #[error("safety margin {0} is invalid; expected a finite number of cells >= 0")]
    InvalidMargin(f64),
}

/// A map file that cannot be read or written: which file, and what was wrong with it.
#[derive(Debug, Error)]
#[error("{}: {kind}", file.display())]
pub struct MapError {
    /// The file (or `<memory>` for parsers fed bytes).
    pub file: PathBuf,
    /// What was wrong.
    pub kind: MapErrorKind,
}

impl MapError {
    pub(crate) fn new(file: impl Into<PathBuf>, kind: MapErrorKind) -> Self {
        Self {
            file: file.into(),
            kind,
        }
    }
}

/// What was wrong with a map file.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum MapErrorKind {
    /// The file could not be opened, read or written (missing, a directory, no permission).
    #[error("cannot {action}: {source}")]
    Io {
        /// `"read"` or `"write"`.
        action: &'static str,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// The file has no bytes.
    #[error("file is empty; expected a map")]
    EmptyFile,
    /// The extension names no format this crate reads.
    #[error(
        "unknown map format {extension:?}; expected .png, .pgm, .yaml/.yml (ROS map_server) or .map (Moving AI)"
    )]
    UnknownFormat {
        /// The extension found (empty when none).
        extension: String,
    },
    /// The image could not be decoded (truncated, corrupt, wrong header).
    #[error("cannot decode image: {0}")]
    Image(String),
    /// A line of a text format is malformed.
    #[error("line {line}: {message}")]
    Syntax {
        /// 1-based line number.
        line: usize,
        /// What was found and what was expected.
        message: String,
    },
    /// A required field is missing or has the wrong type.
    #[error("field `{field}`: {message}")]
    Field {
        /// The field's name.
        field: &'static str,
        /// What was found and what was expected.
        message: String,
    },
    /// The header declares a size that the data does not have.
    #[error("declared size {declared} but {found}")]
    SizeMismatch {
        /// What the header says.
        declared: String,
        /// What the data has.
        found: String,
    },
    /// The grid built from the file is invalid (empty, too large).
    #[error(transparent)]
    Grid(#[from] GridError),
    /// A file referenced by this one (the image of a ROS YAML) failed.
    #[error("referenced image: {0}")]
    Referenced(Box<MapError>),
}

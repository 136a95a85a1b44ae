//! Predicted regions: a yes/no per cell, the output of a learned model after thresholding.
use crate::io::image_file::decode_grey;
use crate::{GridError, MapError, MapErrorKind, OccupancyGrid};
use std::path::Path;

/// A per-cell yes/no map the size of a grid: the region a model predicts as promising
/// (paper §3.4, §3.6), row-major like [`OccupancyGrid`].
///
/// ```
/// use cnrrt_grid::Mask;
/// let m = Mask::from_fn(4, 3, |r, c| r == 1 && c >= 2).unwrap();
/// assert_eq!(m.get(1, 3), Some(true));
/// assert_eq!(m.count(), 2);
/// assert_eq!(m.cells().collect::<Vec<_>>(), vec![(1, 2), (1, 3)]);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Mask {
    width: usize,
    height: usize,
    cells: Vec<bool>,
}

impl Mask {
    /// A mask from row-major values; the length must be `width × height`.
    pub fn from_values(width: usize, height: usize, cells: Vec<bool>) -> Result<Self, GridError> {
        // Same size rules as a grid.
        let grid = OccupancyGrid::from_cells(width, height, cells)?;
        Ok(Self {
            width,
            height,
            cells: grid.cells().to_vec(),
        })
    }

    /// A mask whose cell `(row, col)` is `f(row, col)`.
    pub fn from_fn(
        width: usize,
        height: usize,
        f: impl FnMut(usize, usize) -> bool,
    ) -> Result<Self, GridError> {
        let grid = OccupancyGrid::from_fn(width, height, f)?;
        Self::from_values(width, height, grid.cells().to_vec())
    }

    /// Decodes a PNG/PGM mask: a pixel of value ≥ 128 (light) is in the mask — white marks
    /// the prediction, as models' probability images are drawn.
    pub fn parse_image(bytes: &[u8]) -> Result<Self, MapErrorKind> {
        let grey = decode_grey(bytes)?;
        let (w, h) = (grey.width() as usize, grey.height() as usize);
        let cells = grey.as_raw().iter().map(|&v| v >= 128).collect();
        Ok(Self::from_values(w, h, cells)?)
    }

    /// [`parse_image`](Self::parse_image) of a file.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, MapError> {
        let path = path.as_ref();
        let bytes = crate::io::read_bytes(path)?;
        Self::parse_image(&bytes).map_err(|kind| MapError::new(path, kind))
    }

    /// Columns.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Rows.
    pub fn height(&self) -> usize {
        self.height
    }

    /// Whether `(row, col)` is in the mask; `None` outside the grid.
    pub fn get(&self, row: usize, col: usize) -> Option<bool> {
        (row < self.height && col < self.width).then(|| self.cells[row * self.width + col])
    }

    /// Cells in the mask.
    pub fn count(&self) -> usize {
        self.cells.iter().filter(|&&c| c).count()
    }

    /// The `(row, col)` of every cell in the mask, row-major.
    pub fn cells(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        let w = self.width;
        self.cells
            .iter()
            .enumerate()
            .filter(|(_, v)| **v)
            .map(move |(i, _)| (i / w, i % w))
    }

    /// Whether this mask has the size of `grid`.
    pub fn fits(&self, grid: &OccupancyGrid) -> bool {
        self.width == grid.width() && self.height == grid.height()
    }

    /// The mask as an 8-bit grey PNG (in the mask 255, out 0).
    pub fn encode_png(&self) -> Result<Vec<u8>, MapErrorKind> {
        // A grid whose "occupied" cells are the ones outside the mask encodes to exactly that.
        let inverted = OccupancyGrid::from_cells(
            self.width,
            self.height,
            self.cells.iter().map(|&v| !v).collect(),
        )?;
        crate::io::encode_png(&inverted)
    }
}

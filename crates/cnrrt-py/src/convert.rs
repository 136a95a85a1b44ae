//! Python values to the library's: maps and masks from files or 2-D arrays, points from
//! pairs, and results back to NumPy arrays.
use crate::errors::{MapError, OrRaise, type_error};
use cnrrt::core::Point;
use cnrrt::grid::{GridError, MAX_CELLS, Mask, OccupancyGrid};
use numpy::ndarray::ArrayView2;
use numpy::{Element, PyArray1, PyArray2, PyArrayMethods, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::prelude::*;
use std::path::PathBuf;

/// A map or mask as given: a file to read, or an array's cells (row-major, `true` = set).
pub(crate) enum Source {
    /// A file, read by the library (any format it reads).
    File(PathBuf),
    /// The array's cells, checked and copied.
    Cells {
        width: usize,
        height: usize,
        cells: Vec<bool>,
    },
}

/// `value` as a [`Source`]: a `str` or `os.PathLike` is a file; a NumPy array must be 2-D
/// (rows, columns) of dtype bool or an integer type, and non-zero means set. `what` names the
/// argument in errors.
pub(crate) fn source(value: &Bound<'_, PyAny>, what: &str) -> PyResult<Source> {
    if let Ok(array) = value.cast::<PyUntypedArray>() {
        return cells(array, what);
    }
    if let Ok(path) = value.extract::<PathBuf>() {
        return Ok(Source::File(path));
    }
    Err(type_error(format!(
        "{what} must be a file path (str or os.PathLike) or a 2-D NumPy array; got {}",
        type_name(value)
    )))
}

/// The Python type name of `value`, for messages.
pub(crate) fn type_name(value: &Bound<'_, PyAny>) -> String {
    value
        .get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "an object".to_string())
}

/// The cells of a 2-D array (non-zero = set), after its shape is checked against the grid
/// limits, so an oversized array is refused before anything is copied.
fn cells(array: &Bound<'_, PyUntypedArray>, what: &str) -> PyResult<Source> {
    let shape = array.shape();
    let &[height, width] = shape else {
        return Err(MapError::new_err(format!(
            "{what} array has {} dimensions (shape {shape:?}); expected 2 (rows, columns)",
            shape.len()
        )));
    };
    check_size(width, height).or_raise()?;
    let cells = read_cells(array, what)?;
    Ok(Source::Cells {
        width,
        height,
        cells,
    })
}

/// The grid's own size rule (`GridError::Empty`, `GridError::TooLarge`), checked on the
/// shape alone.
fn check_size(width: usize, height: usize) -> Result<(), GridError> {
    if width == 0 || height == 0 {
        return Err(GridError::Empty { width, height });
    }
    match width.checked_mul(height) {
        Some(n) if n <= MAX_CELLS => Ok(()),
        _ => Err(GridError::TooLarge {
            width,
            height,
            max: MAX_CELLS,
        }),
    }
}

/// Reads the cells of a 2-D array of any accepted dtype, row-major, non-zero = `true`.
fn read_cells(array: &Bound<'_, PyUntypedArray>, what: &str) -> PyResult<Vec<bool>> {
    macro_rules! try_dtype {
        ($($t:ty),*) => {$(
            if let Ok(typed) = array.cast::<PyArray2<$t>>() {
                return nonzero(typed, what);
            }
        )*};
    }
    try_dtype!(bool, u8, i8, u16, i16, u32, i32, u64, i64);
    let dtype = array
        .dtype()
        .str()
        .map(|s| s.to_string())
        .unwrap_or_default();
    Err(type_error(format!(
        "{what} array has dtype {dtype}; expected bool or an integer type \
         (non-zero = set), e.g. array.astype(bool)"
    )))
}

/// Row-major `v != 0` of a typed 2-D array.
fn nonzero<T: Element + Copy + Default + PartialEq>(
    array: &Bound<'_, PyArray2<T>>,
    what: &str,
) -> PyResult<Vec<bool>> {
    let zero = T::default();
    let readonly = array
        .try_readonly()
        .map_err(|e| MapError::new_err(format!("{what} array cannot be read: {e}")))?;
    // `as_slice` also accepts Fortran-ordered arrays, in memory (column-major) order: only a
    // C-contiguous array's memory is row-major.
    if readonly.is_c_contiguous()
        && let Ok(slice) = readonly.as_slice()
    {
        return Ok(slice.iter().map(|&v| v != zero).collect());
    }
    let view: ArrayView2<'_, T> = readonly.as_array();
    Ok(view.iter().map(|&v| v != zero).collect())
}

/// The grid of a [`Source`]: the file loaded by `cnrrt::grid::io::load_map`, or the cells.
/// Runs without the GIL (reading and decoding a file takes milliseconds).
pub(crate) fn grid(py: Python<'_>, source: Source) -> PyResult<OccupancyGrid> {
    match source {
        Source::File(path) => py
            .detach(move || cnrrt::grid::io::load_map(&path))
            .or_raise(),
        Source::Cells {
            width,
            height,
            cells,
        } => OccupancyGrid::from_cells(width, height, cells).or_raise(),
    }
}

/// The mask of a [`Source`]: a PNG/PGM file (light pixels set, `cnrrt plan --mask`) or the
/// array's non-zero cells.
pub(crate) fn mask(source: Source) -> PyResult<Mask> {
    match source {
        Source::File(path) => Mask::load(&path).or_raise(),
        Source::Cells {
            width,
            height,
            cells,
        } => Mask::from_values(width, height, cells).or_raise(),
    }
}

/// `value` as an `[x, y]` pair of numbers (a tuple, list or array of two); `which` names it
/// in the error. Finiteness and position are the library's checks.
pub(crate) fn xy(value: &Bound<'_, PyAny>, which: &str) -> PyResult<[f64; 2]> {
    value.extract::<[f64; 2]>().map_err(|_| {
        let shown = value
            .repr()
            .map(|r| r.to_string())
            .unwrap_or_else(|_| type_name(value));
        type_error(format!(
            "{which} must be a pair (x, y) of numbers (x along the columns, y along the rows); got {shown}"
        ))
    })
}

/// Points as an `(N, 2)` float64 array of `x, y` rows.
pub(crate) fn points<'py>(
    py: Python<'py>,
    points: &[Point],
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = points.iter().flat_map(|p| [p.x, p.y]).collect();
    // Handed over in its shape: one array and its base, where `rows` makes a flat array, its
    // base and a reshaped view (every plan result whose path is read pays for this).
    let shaped = numpy::ndarray::Array2::from_shape_vec((points.len(), 2), flat)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
    Ok(PyArray2::from_owned_array(py, shaped))
}

/// A flat row-major vector as a `(len / columns, columns)` array (moved, not copied).
pub(crate) fn rows<'py, T: Element>(
    py: Python<'py>,
    flat: Vec<T>,
    columns: usize,
) -> PyResult<Bound<'py, PyArray2<T>>> {
    let n = flat.len() / columns.max(1);
    PyArray1::from_vec(py, flat).reshape([n, columns])
}

/// A grid's cells as a `(height, width)` bool array, `True` = occupied.
pub(crate) fn grid_array<'py>(
    py: Python<'py>,
    grid: &OccupancyGrid,
) -> PyResult<Bound<'py, PyArray2<bool>>> {
    rows(py, grid.cells().to_vec(), grid.width())
}

/// A mask as a `(height, width)` bool array, `True` = in the region.
pub(crate) fn mask_array<'py>(
    py: Python<'py>,
    mask: &Mask,
) -> PyResult<Bound<'py, PyArray2<bool>>> {
    let mut values = vec![false; mask.width() * mask.height()];
    for (r, c) in mask.cells() {
        values[r * mask.width() + c] = true;
    }
    rows(py, values, mask.width())
}

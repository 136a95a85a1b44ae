use super::{read_bytes, write_bytes};
use crate::{GridError, MAX_CELLS, MapError, MapErrorKind, OccupancyGrid};
use image::{GrayImage, ImageReader, Limits};
use std::io::Cursor;
use std::path::Path;

/// Decodes an image to 8-bit grey with the size checked before any pixel is decoded.
pub(crate) fn decode_grey(bytes: &[u8]) -> Result<GrayImage, MapErrorKind> {
    let image_err = |e: image::ImageError| MapErrorKind::Image(e.to_string());
    let reader = || {
        ImageReader::new(Cursor::new(bytes))
            .with_guessed_format()
            .map_err(|e| MapErrorKind::Image(e.to_string()))
    };
    let (w, h) = reader()?.into_dimensions().map_err(image_err)?;
    let (w, h) = (w as usize, h as usize);
    if w == 0 || h == 0 {
        return Err(GridError::Empty {
            width: w,
            height: h,
        }
        .into());
    }
    if w.saturating_mul(h) > MAX_CELLS {
        return Err(GridError::TooLarge {
            width: w,
            height: h,
            max: MAX_CELLS,
        }
        .into());
    }
    let mut r = reader()?;
    let mut limits = Limits::default();
    limits.max_image_width = Some(w as u32);
    limits.max_image_height = Some(h as u32);
    limits.max_alloc = Some(1 << 30);
    r.limits(limits);
    Ok(r.decode().map_err(image_err)?.to_luma8())
}

/// Parses PNG or PGM/PNM bytes: a pixel darker than middle grey (value < 128 after conversion
/// to 8-bit grey) is occupied, everything else free. Alpha is ignored.
///
/// ```
/// use cnrrt_grid::{io, OccupancyGrid};
/// let g = OccupancyGrid::from_ascii("#.\n.#").unwrap();
/// assert_eq!(io::parse_image(&io::encode_png(&g).unwrap()).unwrap(), g);
/// assert!(io::parse_image(b"P5 2 2 255\n").is_err()); // truncated PGM
/// ```
pub fn parse_image(bytes: &[u8]) -> Result<OccupancyGrid, MapErrorKind> {
    let grey = decode_grey(bytes)?;
    let cells = grey.as_raw().iter().map(|&v| v < 128).collect();
    Ok(OccupancyGrid::from_cells(
        grey.width() as usize,
        grey.height() as usize,
        cells,
    )?)
}

/// Loads a PNG or PGM map file; see [`parse_image`].
pub fn load_image(path: impl AsRef<Path>) -> Result<OccupancyGrid, MapError> {
    let path = path.as_ref();
    let bytes = read_bytes(path)?;
    parse_image(&bytes).map_err(|k| MapError::new(path, k))
}

fn to_grey(grid: &OccupancyGrid, free: u8) -> GrayImage {
    let pixels = grid
        .cells()
        .iter()
        .map(|&o| if o { 0 } else { free })
        .collect();
    GrayImage::from_raw(grid.width() as u32, grid.height() as u32, pixels)
        .expect("buffer matches the grid size")
}

/// Encodes a grid as an 8-bit grey PNG (occupied black, free white).
pub fn encode_png(grid: &OccupancyGrid) -> Result<Vec<u8>, MapErrorKind> {
    let mut out = Vec::new();
    to_grey(grid, 255)
        .write_to(&mut Cursor::new(&mut out), image::ImageFormat::Png)
        .map_err(|e| MapErrorKind::Image(e.to_string()))?;
    Ok(out)
}

/// Writes a grid as an 8-bit grey PNG (occupied black, free white).
pub fn save_png(grid: &OccupancyGrid, path: impl AsRef<Path>) -> Result<(), MapError> {
    let path = path.as_ref();
    let bytes = encode_png(grid).map_err(|k| MapError::new(path, k))?;
    write_bytes(path, &bytes)
}

pub(crate) fn encode_pgm(grid: &OccupancyGrid, free: u8) -> Vec<u8> {
    let mut out = format!("P5\n{} {}\n255\n", grid.width(), grid.height()).into_bytes();
    out.extend(to_grey(grid, free).as_raw());
    out
}

/// Writes a grid as a binary PGM (P5; occupied 0, free 255).
pub fn save_pgm(grid: &OccupancyGrid, path: impl AsRef<Path>) -> Result<(), MapError> {
    write_bytes(path.as_ref(), &encode_pgm(grid, 255))
}

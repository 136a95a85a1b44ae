//! The checks behind the fuzz targets (see `checks`).
pub mod checks;

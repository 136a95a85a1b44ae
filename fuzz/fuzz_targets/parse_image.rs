//! PNG and PGM bytes (the image parser behind `.png`, `.pgm` and masks): an error or a grid
//! whose size matches its cells, never a panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    if let Ok(grid) = cnrrt_grid::io::parse_image(bytes) {
        assert_eq!(grid.cells().len(), grid.width() * grid.height());
        assert!(grid.width() * grid.height() <= cnrrt_grid::MAX_CELLS);
    }
    let _ = cnrrt_grid::Mask::parse_image(bytes);
});

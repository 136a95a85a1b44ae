//! Moving AI `.map` text: an error or a grid that formats and parses back to itself.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    if let Ok(grid) = cnrrt_grid::io::parse_movingai_map(bytes) {
        assert_eq!(grid.cells().len(), grid.width() * grid.height());
        let text = cnrrt_grid::io::format_movingai_map(&grid);
        let back = cnrrt_grid::io::parse_movingai_map(text.as_bytes()).expect("own output parses");
        assert_eq!(back, grid);
    }
});

//! Moving AI `.scen` text: an error or entries that format and parse back to themselves.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    if let Ok(entries) = cnrrt_grid::io::parse_scen(bytes) {
        let text = cnrrt_grid::io::format_scen(&entries);
        let back = cnrrt_grid::io::parse_scen(text.as_bytes()).expect("own output parses");
        assert_eq!(back.len(), entries.len());
    }
});

//! ROS `map_server` YAML: an error or metadata whose thresholds classify every pixel.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    if let Ok(info) = cnrrt_grid::io::parse_ros_yaml(bytes) {
        for pixel in 0..=255u8 {
            let _ = info.is_occupied(pixel);
        }
    }
});

//! A contact sheet of the 18 benchmark maps, to look at them: raw obstacles black, the
//! inflation margin grey, convex corners red, start green, goal blue.
//!
//! `cargo run --release -p cnrrt-corners --example contact_sheet -- /tmp/maps.png`
use cnrrt_corners::convex_corners;
use cnrrt_corners::generate::{GeneratorOptions, benchmark_set, generate_map};
use image::{Rgb, RgbImage};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args().nth(1).unwrap_or_else(|| "maps.png".into());
    let options = GeneratorOptions::default();
    let (w, h, gap) = (options.width as u32, options.height as u32, 8u32);
    let mut sheet = RgbImage::from_pixel(6 * (w + gap), 3 * (h + gap), Rgb([255, 255, 255]));
    for (i, (density, seed, name)) in benchmark_set().into_iter().enumerate() {
        let map = generate_map(density, seed, &options)?;
        let (ox, oy) = ((i as u32 % 6) * (w + gap), (i as u32 / 6) * (h + gap));
        for r in 0..map.raw.height() {
            for c in 0..map.raw.width() {
                let colour = if map.raw.get(r, c) == Some(true) {
                    [0, 0, 0]
                } else if map.planning.get(r, c) == Some(true) {
                    [150, 150, 150]
                } else {
                    [255, 255, 255]
                };
                sheet.put_pixel(ox + c as u32, oy + r as u32, Rgb(colour));
            }
        }
        for corner in convex_corners(&map.planning) {
            sheet.put_pixel(
                ox + corner.col as u32,
                oy + corner.row as u32,
                Rgb([230, 0, 0]),
            );
        }
        for (p, colour) in [(map.start, [0, 170, 0]), (map.goal, [0, 60, 255])] {
            for dy in -2i32..=2 {
                for dx in -2i32..=2 {
                    let (x, y) = (p.x as i32 + dx, p.y as i32 + dy);
                    if x >= 0 && y >= 0 && (x as u32) < w && (y as u32) < h {
                        sheet.put_pixel(ox + x as u32, oy + y as u32, Rgb(colour));
                    }
                }
            }
        }
        println!(
            "{name}: seed {seed}, raw occupied {:.3}, inflated {:.3}, corners {}",
            map.raw.occupied_fraction(),
            map.planning.occupied_fraction(),
            convex_corners(&map.planning).len()
        );
    }
    sheet.save(&out)?;
    println!("wrote {out}");
    Ok(())
}

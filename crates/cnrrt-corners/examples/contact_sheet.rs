//! A contact sheet of the 18 benchmark maps, or (with `families`) of the first six maps of each
//! map family, to look at them: raw obstacles black, the inflation margin grey, convex corners
//! red, start green, goal blue.
//!
//! `cargo run --release -p cnrrt-corners --example contact_sheet -- /tmp/maps.png [families]`
use cnrrt_core::Point;
use cnrrt_corners::convex_corners;
use cnrrt_grid::OccupancyGrid;
use cnrrt_grid::families::{Family, city_crop, generate_family_map};
use cnrrt_grid::generate::{GeneratorOptions, benchmark_set, generate_map};
use image::{Rgb, RgbImage};

/// One tile: name, raw map, planning grid, start, goal.
type Tile = (String, OccupancyGrid, OccupancyGrid, Point, Point);

fn tiles(families: bool) -> Result<Vec<Tile>, Box<dyn std::error::Error>> {
    let options = GeneratorOptions::default();
    let mut out = Vec::new();
    if !families {
        for (density, seed, name) in benchmark_set() {
            let m = generate_map(density, seed, &options)?;
            out.push((
                format!("{name}: seed {seed}"),
                m.raw,
                m.planning,
                m.start,
                m.goal,
            ));
        }
        return Ok(out);
    }
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/movingai");
    let cities = [
        cnrrt_grid::io::load_map(root.join("Boston_0_256.map"))?,
        cnrrt_grid::io::load_map(root.join("Paris_0_256.map"))?,
    ];
    for family in Family::SYNTHETIC.into_iter().chain([Family::CityCrop]) {
        for seed in 1..=6u64 {
            let m = match family {
                Family::CityCrop => city_crop(&cities[seed as usize % 2], seed, &options)?,
                f => generate_family_map(f, seed, &options)?,
            };
            out.push((
                format!("{family} {seed}"),
                m.raw,
                m.planning,
                m.start,
                m.goal,
            ));
        }
    }
    Ok(out)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args().nth(1).unwrap_or_else(|| "maps.png".into());
    let tiles = tiles(std::env::args().nth(2).as_deref() == Some("families"))?;
    let options = GeneratorOptions::default();
    let (w, h, gap) = (options.width as u32, options.height as u32, 8u32);
    let rows = tiles.len().div_ceil(6) as u32;
    let mut sheet = RgbImage::from_pixel(6 * (w + gap), rows * (h + gap), Rgb([255, 255, 255]));
    for (i, (name, raw, planning, start, goal)) in tiles.into_iter().enumerate() {
        let (ox, oy) = ((i as u32 % 6) * (w + gap), (i as u32 / 6) * (h + gap));
        for r in 0..raw.height() {
            for c in 0..raw.width() {
                let colour = if raw.get(r, c) == Some(true) {
                    [0, 0, 0]
                } else if planning.get(r, c) == Some(true) {
                    [150, 150, 150]
                } else {
                    [255, 255, 255]
                };
                sheet.put_pixel(ox + c as u32, oy + r as u32, Rgb(colour));
            }
        }
        let corners = convex_corners(&planning);
        for corner in &corners {
            sheet.put_pixel(
                ox + corner.col as u32,
                oy + corner.row as u32,
                Rgb([230, 0, 0]),
            );
        }
        for (p, colour) in [(start, [0, 170, 0]), (goal, [0, 60, 255])] {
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
            "{name}: raw occupied {:.3}, inflated {:.3}, corners {}",
            raw.occupied_fraction(),
            planning.occupied_fraction(),
            corners.len()
        );
    }
    sheet.save(&out)?;
    println!("wrote {out}");
    Ok(())
}

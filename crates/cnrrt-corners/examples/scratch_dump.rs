//! Scratch.
use cnrrt_corners::families::{Family, generate_family_map};
use cnrrt_corners::generate::{Density, GeneratorOptions, generate_map};
fn main() {
    let kind = std::env::args().nth(1).unwrap();
    let seed: u64 = std::env::args().nth(2).unwrap().parse().unwrap();
    let o = GeneratorOptions::default();
    let (raw, s, g) = match kind.as_str() {
        "hard" => { let m = generate_map(Density::Hard, seed, &o).unwrap(); (m.raw, m.start, m.goal) }
        f => { let m = generate_family_map(f.parse::<Family>().unwrap(), seed, &o).unwrap(); (m.raw, m.start, m.goal) }
    };
    cnrrt_grid::io::save_map(&raw, format!("/tmp/scratch/{kind}{seed}.png")).unwrap();
    println!("--start {},{} --goal {},{}", s.x, s.y, g.x, g.y);
}

//! Generating a dataset and writing it to disk.
use crate::encoding::{encode_input, octile_walk_channel, path_mask, walk_channel, waypoint_mask};
use crate::npy;
use cnrrt_core::{Point, Problem, SeededRng};
use cnrrt_grid::OccupancyGrid;
use cnrrt_grid::families::{Family, city_crop, generate_family_map, rotated_city_crop};
use cnrrt_grid::generate::{Density, GenerateError, GeneratorOptions, generate_map, sample_pairs};
use rayon::prelude::*;
use serde::Serialize;
use std::path::Path;
use std::time::Instant;

/// What to generate. [`Default`]: 400 maps (densities in turn) × 10 pairs, margin 2.
#[derive(Clone, Debug, PartialEq)]
pub struct DatasetOptions {
    /// Maps to generate; the kinds cycle: sparse, medium, hard, then each of `families`.
    pub maps: usize,
    /// Map families mixed in after the three densities (none by default, the paper's data).
    /// [`Family::CityCrop`] crops `cities` in turn and needs at least one.
    pub families: Vec<Family>,
    /// Source maps of the city crops (street maps, e.g. Berlin_0_256 … Berlin_0_1024): city
    /// crop `k` of the dataset crops `cities[k % cities.len()]`.
    pub cities: Vec<OccupancyGrid>,
    /// Names of `cities`, in the same order, written to `index.json` so a dataset says which
    /// city and scale each crop came from (a missing name is written as `city k`).
    pub city_names: Vec<String>,
    /// Turn every city crop by a random angle ([`rotated_city_crop`]) instead of one of the
    /// square's 8 orientations ([`city_crop`]); off by default, the shipped model's data.
    pub rotate_city_crops: bool,
    /// Start–goal pairs per map (paper: 10).
    pub pairs_per_map: usize,
    /// Seed of the first map; map `i` uses `first_seed + i`. The default, 10 000, keeps clear
    /// of the benchmark fixtures' seeds (101–306), so no benchmark map is trained on.
    pub first_seed: u64,
    /// The generator settings (size, margin, start–goal distance).
    pub generator: GeneratorOptions,
}

impl Default for DatasetOptions {
    fn default() -> Self {
        Self {
            maps: 400,
            families: Vec::new(),
            cities: Vec::new(),
            city_names: Vec::new(),
            rotate_city_crops: false,
            pairs_per_map: 10,
            first_seed: 10_000,
            generator: GeneratorOptions::default(),
        }
    }
}

/// Which part of the data a map belongs to: by map index, `i % 10` of 0–7 train, 8
/// validation, 9 test — held out by map, never by pair.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Split {
    /// Training.
    Train,
    /// Validation (model selection).
    Val,
    /// Test (reported once).
    Test,
}

impl Split {
    fn of(map: usize) -> Self {
        match map % 10 {
            8 => Split::Val,
            9 => Split::Test,
            _ => Split::Train,
        }
    }
}

/// Which generator made a map.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapKind {
    /// The benchmark generator's polygons at a density.
    Polygons(Density),
    /// A map family (`cnrrt_grid::families`).
    Family(Family),
}

impl MapKind {
    /// The kinds map `i` cycles through.
    fn of(i: usize, families: &[Family]) -> Self {
        let n = 3 + families.len();
        match i % n {
            k if k < 3 => MapKind::Polygons(Density::ALL[k]),
            k => MapKind::Family(families[k - 3]),
        }
    }
}

/// One generated map.
#[derive(Clone, Debug, PartialEq)]
pub struct MapRecord {
    /// The generator and its density or family.
    pub kind: MapKind,
    /// Generator seed.
    pub seed: u64,
    /// The planning grid (inflated by the margin).
    pub planning: OccupancyGrid,
    /// Its split.
    pub split: Split,
}

/// One query with its labels.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Index into [`Dataset::maps`].
    pub map: usize,
    /// Start (a cell centre).
    pub start: Point,
    /// Goal (a cell centre).
    pub goal: Point,
    /// LTA*'s intermediate waypoints.
    pub waypoints: Vec<Point>,
    /// LTA*'s optimal length.
    pub length: f64,
    /// Waypoint-region mask, rows packed 8 cells to a byte ([`npy::pack_rows`]).
    pub waypoint_mask: Vec<u8>,
    /// Path-region mask, packed the same way.
    pub path_mask: Vec<u8>,
}

/// A generated dataset.
#[derive(Clone, Debug, PartialEq)]
pub struct Dataset {
    /// The maps.
    pub maps: Vec<MapRecord>,
    /// The queries, map by map.
    pub samples: Vec<Sample>,
    /// Wall-clock generation time.
    pub seconds: f64,
    /// The options used.
    pub options: DatasetOptions,
}

/// Why a dataset could not be made or written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum DatasetError {
    /// The generator refused a map.
    #[error(transparent)]
    Generate(#[from] GenerateError),
    /// Zero maps or pairs.
    #[error("{0} = 0; expected at least 1")]
    Zero(&'static str),
    /// City crops were asked for without a source map.
    #[error("the city-crop family needs at least one source map; pass a city map (--cities)")]
    NoCity,
    /// Turned city crops were asked for without the city-crop family.
    #[error(
        "turning city crops (--rotate-city-crops) needs the city-crop family; add city-crop to --families or drop the option"
    )]
    RotateWithoutCityCrops,
    /// A file could not be written.
    #[error("{path}: cannot write: {source}")]
    Io {
        /// The file.
        path: String,
        /// The error.
        source: std::io::Error,
    },
}

/// The index into `o.cities` of map `i`, when map `i` is a city crop: the crops take the
/// cities in turn.
fn city_of(i: usize, o: &DatasetOptions) -> usize {
    (i / (3 + o.families.len())) % o.cities.len().max(1)
}

/// The name `index.json` gives city `k`.
fn city_name(k: usize, o: &DatasetOptions) -> String {
    o.city_names
        .get(k)
        .cloned()
        .unwrap_or_else(|| format!("city {k}"))
}

fn make_map(i: usize, o: &DatasetOptions) -> Result<(MapRecord, Vec<Sample>), DatasetError> {
    let kind = MapKind::of(i, &o.families);
    let seed = o.first_seed + i as u64;
    let planning = match kind {
        MapKind::Polygons(density) => generate_map(density, seed, &o.generator)?.planning,
        MapKind::Family(Family::CityCrop) => {
            let city = o.cities.get(city_of(i, o)).ok_or(DatasetError::NoCity)?;
            if o.rotate_city_crops {
                rotated_city_crop(city, seed, &o.generator)?.planning
            } else {
                city_crop(city, seed, &o.generator)?.planning
            }
        }
        MapKind::Family(family) => generate_family_map(family, seed, &o.generator)?.planning,
    };
    let mut rng = SeededRng::new(seed ^ 0x0da7_a5e7);
    let pairs = sample_pairs(&planning, o.pairs_per_map, &o.generator, &mut rng);
    let width = planning.width();
    let mut samples = Vec::with_capacity(pairs.len());
    for (start, goal) in pairs {
        let problem =
            Problem::new(start, goal, planning.bounds()).expect("generated pairs lie in the map");
        let lta = cnrrt_lta::lta_star(&planning, &problem).expect("generated pairs are valid");
        if !lta.solution.is_success() {
            continue; // cannot happen: pairs are reachable by construction
        }
        let waypoints = lta.waypoints().to_vec();
        samples.push(Sample {
            map: i,
            start,
            goal,
            length: lta.solution.length,
            waypoint_mask: npy::pack_rows(&waypoint_mask(&planning, &waypoints), width),
            path_mask: npy::pack_rows(&path_mask(&planning, &lta.solution.path), width),
            waypoints,
        });
    }
    Ok((
        MapRecord {
            kind,
            seed,
            planning,
            split: Split::of(i),
        },
        samples,
    ))
}

/// Generates the dataset on all cores; `on_map_done(done_so_far)` is called after each map
/// (for a progress bar). The result does not depend on the number of threads.
pub fn build(
    options: &DatasetOptions,
    on_map_done: impl Fn(usize) + Sync,
) -> Result<Dataset, DatasetError> {
    if options.maps == 0 {
        return Err(DatasetError::Zero("maps"));
    }
    if options.pairs_per_map == 0 {
        return Err(DatasetError::Zero("pairs_per_map"));
    }
    if options.families.contains(&Family::CityCrop) && options.cities.is_empty() {
        return Err(DatasetError::NoCity);
    }
    if options.rotate_city_crops && !options.families.contains(&Family::CityCrop) {
        return Err(DatasetError::RotateWithoutCityCrops);
    }
    let started = Instant::now();
    let done = std::sync::atomic::AtomicUsize::new(0);
    let parts: Vec<Result<(MapRecord, Vec<Sample>), DatasetError>> = (0..options.maps)
        .into_par_iter()
        .map(|i| {
            let r = make_map(i, options);
            on_map_done(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1);
            r
        })
        .collect();
    let mut maps = Vec::with_capacity(options.maps);
    let mut samples = Vec::new();
    for part in parts {
        let (m, s) = part?;
        maps.push(m);
        samples.extend(s);
    }
    Ok(Dataset {
        maps,
        samples,
        seconds: started.elapsed().as_secs_f64(),
        options: options.clone(),
    })
}

#[derive(Serialize)]
struct Index<'a> {
    format: &'static str,
    width: usize,
    height: usize,
    maps: usize,
    samples: usize,
    pairs_per_map: usize,
    margin: f64,
    first_seed: u64,
    families: Vec<&'static str>,
    cities: Vec<String>,
    rotate_city_crops: bool,
    generation_seconds: f64,
    encoding: &'static str,
    files: serde_json::Value,
    splits: serde_json::Value,
    map_list: Vec<serde_json::Value>,
    #[serde(skip)]
    _marker: std::marker::PhantomData<&'a ()>,
}

fn write_file(
    path: &Path,
    bytes: impl FnOnce(&mut Vec<u8>) -> std::io::Result<()>,
) -> Result<(), DatasetError> {
    let mut buf = Vec::new();
    let err = |source| DatasetError::Io {
        path: path.display().to_string(),
        source,
    };
    bytes(&mut buf).map_err(err)?;
    std::fs::write(path, buf).map_err(err)
}

/// Writes `data` into `dir` (created if needed): `maps.npy`, `samples.npy`, `waypoints.npy`,
/// `paths.npy`, `waypoint_cells.npy`, `walks.npy`, `octile_walks.npy`, `encoding_check.npy` and `index.json` (described in `docs/dataset.md`).
pub fn write(data: &Dataset, dir: &Path) -> Result<(), DatasetError> {
    std::fs::create_dir_all(dir).map_err(|source| DatasetError::Io {
        path: dir.display().to_string(),
        source,
    })?;
    let (w, h) = (data.options.generator.width, data.options.generator.height);
    let maps: Vec<u8> = data
        .maps
        .iter()
        .flat_map(|m| m.planning.cells().iter().map(|&c| u8::from(c)))
        .collect();
    write_file(&dir.join("maps.npy"), |b| {
        npy::write(b, &[data.maps.len(), h, w], &maps)
    })?;
    let rows: Vec<i32> = data
        .samples
        .iter()
        .flat_map(|s| {
            [
                s.map as i32,
                s.start.x as i32,
                s.start.y as i32,
                s.goal.x as i32,
                s.goal.y as i32,
            ]
        })
        .collect();
    write_file(&dir.join("samples.npy"), |b| {
        npy::write(b, &[data.samples.len(), 5], &rows)
    })?;
    let packed = w.div_ceil(8);
    let wp: Vec<u8> = data
        .samples
        .iter()
        .flat_map(|s| s.waypoint_mask.iter().copied())
        .collect();
    write_file(&dir.join("waypoints.npy"), |b| {
        npy::write(b, &[data.samples.len(), h, packed], &wp)
    })?;
    let pm: Vec<u8> = data
        .samples
        .iter()
        .flat_map(|s| s.path_mask.iter().copied())
        .collect();
    write_file(&dir.join("paths.npy"), |b| {
        npy::write(b, &[data.samples.len(), h, packed], &pm)
    })?;
    // One row per LTA* waypoint, so recall of the true waypoints can be measured exactly.
    let corner_rows: Vec<i32> = data
        .samples
        .iter()
        .enumerate()
        .flat_map(|(i, s)| {
            s.waypoints
                .iter()
                .flat_map(move |p| [i as i32, p.x as i32, p.y as i32])
        })
        .collect();
    write_file(&dir.join("waypoint_cells.npy"), |b| {
        npy::write(b, &[corner_rows.len() / 3, 3], &corner_rows)
    })?;
    // The walk channels of every sample (docs/dataset.md): the fourth and fifth input
    // channels of walk-encoded models, written so that training reads the bytes the
    // predictor makes. One at a time, each about 1.25 GB for the full dataset.
    type Channel = fn(&OccupancyGrid, &Point, &Point) -> Vec<u8>;
    for (file, channel) in [
        ("walks.npy", walk_channel as Channel),
        ("octile_walks.npy", octile_walk_channel),
    ] {
        let bytes: Vec<u8> = data
            .samples
            .par_iter()
            .flat_map_iter(|s| channel(&data.maps[s.map].planning, &s.start, &s.goal))
            .collect();
        write_file(&dir.join(file), |b| {
            npy::write(b, &[data.samples.len(), h, w], &bytes)
        })?;
    }
    let check: Vec<f32> = data
        .samples
        .iter()
        .take(2)
        .flat_map(|s| encode_input(&data.maps[s.map].planning, &s.start, &s.goal))
        .collect();
    let n_check = data.samples.len().min(2);
    write_file(&dir.join("encoding_check.npy"), |b| {
        npy::write(b, &[n_check, 3, h, w], &check)
    })?;
    let split_of = |s: Split| -> Vec<usize> {
        (0..data.maps.len())
            .filter(|&i| data.maps[i].split == s)
            .collect()
    };
    let index = Index {
        format: "cnrrt-dataset 1",
        width: w,
        height: h,
        maps: data.maps.len(),
        samples: data.samples.len(),
        pairs_per_map: data.options.pairs_per_map,
        margin: data.options.generator.margin,
        first_seed: data.options.first_seed,
        families: data.options.families.iter().map(|f| f.name()).collect(),
        // Only the cities a crop was cut from: none when the city-crop family is not used.
        cities: if data.options.families.contains(&Family::CityCrop) {
            (0..data.options.cities.len())
                .map(|k| city_name(k, &data.options))
                .collect()
        } else {
            Vec::new()
        },
        rotate_city_crops: data.options.rotate_city_crops,
        generation_seconds: data.seconds,
        encoding: "3 channels: free, occupied (planning grid), start/goal discs of radius 3",
        files: serde_json::json!({
            "maps": "maps.npy uint8 (maps, H, W): planning grid, 1 = occupied",
            "samples": "samples.npy int32 (samples, 5): map, start x, start y, goal x, goal y",
            "waypoints": "waypoints.npy uint8 (samples, H, ceil(W/8)): packbits of the waypoint mask (radius 6)",
            "paths": "paths.npy uint8 (samples, H, ceil(W/8)): packbits of the path mask (radius 3)",
            "waypoint_cells": "waypoint_cells.npy int32 (waypoints, 3): sample, x, y of every LTA* intermediate waypoint",
            "encoding_check": "encoding_check.npy float32 (2, 3, H, W): the Rust encoding of samples 0 and 1",
            "walks": "walks.npy uint8 (samples, H, W): the walk channel (255 on the shortest 4-connected walks, falling with the detour, 0 where no walk reaches), the fourth input channel of walk-encoded models",
            "octile_walks": "octile_walks.npy uint8 (samples, H, W): the octile walk channel (255 on the cheapest 8-connected walks, falling with the detour, 0 where no walk reaches), the fifth input channel of octile-walk models",
        }),
        splits: serde_json::json!({
            "train": split_of(Split::Train),
            "val": split_of(Split::Val),
            "test": split_of(Split::Test),
        }),
        map_list: data
            .maps
            .iter()
            .enumerate()
            .map(|(i, m)| match m.kind {
                MapKind::Polygons(d) => {
                    serde_json::json!({"density": d, "seed": m.seed, "split": m.split})
                }
                MapKind::Family(f @ Family::CityCrop) => serde_json::json!({
                    "family": f,
                    "city": city_name(city_of(i, &data.options), &data.options),
                    "seed": m.seed,
                    "split": m.split,
                }),
                MapKind::Family(f) => {
                    serde_json::json!({"family": f, "seed": m.seed, "split": m.split})
                }
            })
            .collect(),
        _marker: std::marker::PhantomData,
    };
    let text = serde_json::to_string_pretty(&index).expect("the index serialises");
    write_file(&dir.join("index.json"), |b| {
        b.extend_from_slice(text.as_bytes());
        Ok(())
    })
}

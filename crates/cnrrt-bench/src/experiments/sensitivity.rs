//! `cnrrt-bench sensitivity`: Convex-Neural RRT* over α_pred × α_explore on generated maps
//! (sensitivity.md and the heatmaps sensitivity-<metric>-<difficulty>.svg; paper §4.3).
use super::Failure;
use crate::Posed;
use crate::plot::heatmap;
use crate::report::{heading, save};
use crate::{DENSITIES, Stat, density_name};
use cnrrt::Query;
use cnrrt::grid::generate::{GeneratorOptions, generate_map, sample_pairs};
use cnrrt::{Guidance, PlanOptions, PlannerKind};
use std::fmt::Write as _;
use std::path::Path;

/// Runs Convex-Neural RRT* `runs` times per setting on `maps` generated maps per difficulty
/// and writes the tables and heatmaps into `out`.
pub fn sensitivity(maps: u64, runs: u64, model: Option<&Path>, out: &Path) -> Result<(), Failure> {
    let predictor = cnrrt::load_predictor(model)?;
    let alpha_pred = [0.0, 0.1, 0.3, 0.5, 0.7, 0.9]; // 0: no preference for predicted corners (§4.3)
    let alpha_explore = [0.0, 0.1, 0.2, 0.3, 0.4];
    let options = GeneratorOptions::default();
    let kind = PlannerKind::ConvexNeuralRrtStar;
    // (difficulty, query, LTA* length, prediction) for `maps` generated maps per difficulty;
    // seeds 50 000 + … are clear of the benchmark (101–306) and training (10 000 + i) maps.
    let mut problems = Vec::new();
    for (d, density) in DENSITIES.iter().enumerate() {
        for m in 0..maps {
            let seed = 50_000 + 1000 * d as u64 + m;
            let map = generate_map(*density, seed, &options)?;
            let mut rng = cnrrt::core::SeededRng::new(seed);
            let Some((start, goal)) = sample_pairs(&map.planning, 1, &options, &mut rng)
                .into_iter()
                .next()
            else {
                continue;
            };
            let name = format!("{density}/{seed}");
            let posed = Posed::prepare(map.raw, options.margin, Query::new(start, goal), &name)?;
            let exact = PlanOptions::paper(0);
            let opt = (posed.plan(PlannerKind::LtaStar, Guidance::None, &exact)?)
                .solution
                .length;
            let prediction = posed.map.predict(&predictor, &posed.query)?;
            problems.push((d, posed, opt, prediction));
        }
    }
    let bar = cnrrt_dataset::progress_bar(
        problems.len() * alpha_pred.len() * alpha_explore.len() * runs as usize,
        "runs",
    );
    // cells[d][row = alpha_pred][col = alpha_explore] = (excess, time, smooth, successes, runs)
    let mut cells =
        vec![
            vec![
                vec![(Vec::new(), Vec::new(), Vec::new(), 0usize, 0usize); alpha_explore.len()];
                alpha_pred.len()
            ];
            3
        ];
    let mut done = 0;
    for (d, query, opt, prediction) in &problems {
        for (r, &ap) in alpha_pred.iter().enumerate() {
            for (c, &ae) in alpha_explore.iter().enumerate() {
                let sampler = cnrrt::SamplerOptions {
                    alpha_explore: ae,
                    alpha_pred: ap,
                    ..cnrrt::SamplerOptions::default()
                };
                for seed in 0..runs {
                    let options = PlanOptions {
                        sampler: Some(sampler),
                        ..PlanOptions::paper(seed)
                    };
                    let guidance = Guidance::Prediction(prediction);
                    let s = query.plan(kind, guidance, &options)?.solution;
                    let cell = &mut cells[*d][r][c];
                    cell.4 += 1;
                    // Planning time only: the prediction is made once per map and is the
                    // same for every setting.
                    cell.1
                        .push((s.elapsed - s.inference.unwrap_or_default()).as_secs_f64() * 1e3);
                    if s.is_success() {
                        cell.0.push(100.0 * (s.length / opt - 1.0));
                        cell.2.push(s.smoothness);
                        cell.3 += 1;
                    }
                    done += 1;
                    bar.set_position(done);
                }
            }
        }
    }
    bar.finish_and_clear();
    let mut md = heading(
        "Sensitivity to α_pred and α_explore (paper §4.3)",
        &format!("`cargo run --release -p cnrrt-bench -- sensitivity --maps {maps} --runs {runs}`"),
    );
    writeln!(
        md,
        "Convex-Neural RRT* on {maps} generated maps per difficulty (generator seeds 50 000 + 1000·d + m, one start–goal pair each), {runs} runs per setting and map, paper parameters otherwise. Rows α_pred, columns α_explore. Length as excess over the LTA* optimum (%), time = planning time (the one inference per map excluded), smoothness in radians, success in %.\n"
    )?;
    let metrics: [(&str, &str); 4] = [
        ("length", "length excess over LTA* (%)"),
        ("time", "planning time (ms)"),
        ("smoothness", "smoothness (rad)"),
        ("success", "success (%)"),
    ];
    for (d, density) in DENSITIES.iter().enumerate() {
        writeln!(md, "## {}\n", density_name(*density))?;
        for (mi, (key, label)) in metrics.iter().enumerate() {
            let values: Vec<Vec<Option<f64>>> = cells[d]
                .iter()
                .map(|row| {
                    row.iter()
                        .map(|cell| match mi {
                            0 => Stat::of(cell.0.iter().copied()).map(|s| s.mean),
                            1 => Stat::of(cell.1.iter().copied()).map(|s| s.mean),
                            2 => Stat::of(cell.2.iter().copied()).map(|s| s.mean),
                            _ => (cell.4 > 0).then(|| 100.0 * cell.3 as f64 / cell.4 as f64),
                        })
                        .collect()
                })
                .collect();
            writeln!(md, "**{label}**\n")?;
            write!(md, "| α_pred \\ α_explore |")?;
            for ae in alpha_explore {
                write!(md, " {ae} |")?;
            }
            writeln!(md)?;
            writeln!(md, "|---|{}", "---|".repeat(alpha_explore.len()))?;
            for (r, ap) in alpha_pred.iter().enumerate() {
                write!(md, "| {ap} |")?;
                for v in &values[r] {
                    write!(md, " {} |", v.map_or("–".into(), |v| format!("{v:.2}")))?;
                }
                writeln!(md)?;
            }
            writeln!(md)?;
            let svg = heatmap(
                &format!("{label}, {} maps", density_name(*density)),
                "α_explore",
                "α_pred",
                &alpha_explore,
                &alpha_pred,
                &values,
                |v| format!("{v:.2}"),
            );
            let file = format!("sensitivity-{key}-{}.svg", density_name(*density));
            save(out, &file, &svg)?;
        }
    }
    save(out, "sensitivity.md", &md)?;
    print!("{md}");
    Ok(())
}

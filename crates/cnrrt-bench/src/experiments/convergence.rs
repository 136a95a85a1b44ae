//! `cnrrt-bench convergence`: best cost over the LTA* optimum against iteration, per
//! difficulty (convergence.md and convergence-<difficulty>.svg/.png; paper §4.4).
use super::Failure;
use crate::plot::{COLORS, Series, line_chart};
use crate::report::{heading, save};
use crate::{DENSITIES, SAMPLING_PLANNERS, density_name, fixture_problems};
use cnrrt::{Guidance, PlanOptions, PlannerKind};
use std::fmt::Write as _;
use std::path::Path;

/// Runs the four sampling planners `seeds` times per fixture map for `iterations` each
/// (Convex-Neural RRT*'s early stop off) and writes the curves and the table into `out`.
pub fn convergence(
    seeds: u64,
    iterations: usize,
    model: Option<&Path>,
    out: &Path,
) -> Result<(), Failure> {
    let problems = fixture_problems(crate::fixtures_dir())?;
    let predictor = cnrrt::load_predictor(model)?;
    let planners = SAMPLING_PLANNERS;
    let optimum: Vec<f64> = problems
        .iter()
        .map(|p| {
            let exact = p
                .posed
                .plan(PlannerKind::LtaStar, Guidance::None, &PlanOptions::paper(0));
            exact.map(|plan| plan.solution.length)
        })
        .collect::<Result<_, _>>()?;
    let bar = cnrrt_dataset::progress_bar(problems.len() * planners.len() * seeds as usize, "runs");
    // curves[difficulty][planner][iteration] = (sum of cost / optimum, runs solved)
    let mut curves = vec![vec![vec![(0.0f64, 0usize); iterations]; planners.len()]; 3];
    let mut runs_per = [0usize; 3];
    let mut done = 0;
    for (pi, p) in problems.iter().enumerate() {
        let d = DENSITIES.iter().position(|&d| d == p.density).unwrap_or(0);
        runs_per[d] += seeds as usize;
        for (k, &kind) in planners.iter().enumerate() {
            let mut config = kind.paper_config();
            config.max_iterations = iterations;
            config.early_stop = None;
            let paper = PlanOptions {
                config: Some(config),
                ..PlanOptions::paper(0)
            };
            // One prediction per planner for every seed (joined by Neural Connect for Neural
            // Informed RRT*), as the model would make it.
            let (map, query) = (&p.posed.map, &p.posed.query);
            let regions = map.predict_for(kind, &predictor, query, &paper)?;
            for seed in 0..seeds {
                let options = PlanOptions {
                    seed,
                    ..paper.clone()
                };
                let guidance = Guidance::Prediction(&regions);
                let s = p.posed.plan(kind, guidance, &options)?.solution;
                for (i, slot) in curves[d][k].iter_mut().enumerate() {
                    let c = s
                        .cost_trace
                        .get(i)
                        .or(s.cost_trace.last())
                        .copied()
                        .unwrap_or(f64::INFINITY);
                    if c.is_finite() {
                        slot.0 += c / optimum[pi];
                        slot.1 += 1;
                    }
                }
                done += 1;
                bar.set_position(done);
            }
        }
    }
    bar.finish_and_clear();
    let mut md = heading(
        "Convergence (paper §4.4)",
        &format!(
            "`cargo run --release -p cnrrt-bench -- convergence --seeds {seeds} --iterations {iterations}`"
        ),
    );
    writeln!(
        md,
        "Best path cost divided by the LTA* optimum, averaged at each iteration over the runs that have a path by then (18 fixture maps, {seeds} seeds per planner and map, paper parameters, Convex-Neural RRT*'s early stop off so every curve runs {iterations} iterations). The share of runs with a path is in the table; the dashed line is the optimum.\n"
    )?;
    writeln!(
        md,
        "| difficulty | planner | solved at 100 it | solved at {iterations} it | cost/optimum at 100 | at 500 | at {iterations} |"
    )?;
    writeln!(md, "|---|---|---|---|---|---|---|")?;
    for (d, density) in DENSITIES.iter().enumerate() {
        let mut series = Vec::new();
        for (k, &kind) in planners.iter().enumerate() {
            let c = &curves[d][k];
            let points: Vec<(f64, f64)> = c
                .iter()
                .enumerate()
                .map(|(i, &(sum, n))| {
                    (
                        (i + 1) as f64,
                        if n * 2 >= runs_per[d] {
                            sum / n as f64
                        } else {
                            f64::NAN
                        },
                    )
                })
                .collect();
            let at = |i: usize| {
                c.get(i.min(iterations) - 1)
                    .map_or("–".to_string(), |&(sum, n)| {
                        if n > 0 {
                            format!("{:.3}", sum / n as f64)
                        } else {
                            "–".into()
                        }
                    })
            };
            let solved = |i: usize| {
                c.get(i.min(iterations) - 1)
                    .map_or("–".to_string(), |&(_, n)| {
                        format!("{:.0}%", 100.0 * n as f64 / runs_per[d].max(1) as f64)
                    })
            };
            writeln!(
                md,
                "| {} | {} | {} | {} | {} | {} | {} |",
                density_name(*density),
                kind.name(),
                solved(100),
                solved(iterations),
                at(100),
                at(500),
                at(iterations)
            )?;
            series.push(Series {
                label: kind.name().into(),
                points,
                color: COLORS[k],
                dashed: false,
            });
        }
        series.push(Series {
            label: "LTA* optimum".into(),
            points: vec![(1.0, 1.0), (iterations as f64, 1.0)],
            color: COLORS[4],
            dashed: true,
        });
        let svg = line_chart(
            &format!("Convergence on {} maps", density_name(*density)),
            "iteration",
            "best cost / LTA* optimum",
            &series,
        );
        let file = format!("convergence-{}.svg", density_name(*density));
        save(out, &file, &svg)?;
        cnrrt::picture::write_picture(&out.join(file.replace(".svg", ".png")), &svg)?;
    }
    writeln!(
        md,
        "\n![sparse](convergence-sparse.png) ![medium](convergence-medium.png) ![hard](convergence-hard.png)"
    )?;
    save(out, "convergence.md", &md)?;
    print!("{md}");
    Ok(())
}

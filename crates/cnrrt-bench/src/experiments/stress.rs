//! `cnrrt-bench stress`: the seeded stress sweep of [`crate::stress`], written as stress.md.
use super::Failure;
use crate::report::{provenance, save};
use crate::stress::{
    ENDPOINTS, StressOptions, StressOutcome, check_problem, stress_problem, stress_variants,
};
use crate::{DENSITIES, density_name};
use rayon::prelude::*;
use std::path::Path;

/// Checks `options.problems` generated problems on all cores and writes stress.md into
/// `out`; an error when any invariant is broken.
pub fn stress(options: StressOptions, out: &Path) -> Result<(), Failure> {
    let planners = stress_variants();
    let started = std::time::Instant::now();
    let bar = cnrrt_dataset::progress_bar(options.problems, "runs");
    let outcomes: Vec<Option<StressOutcome>> = (0..options.problems)
        .into_par_iter()
        .map(|i| {
            let o = stress_problem(&options, i)
                .map(|p| check_problem(&p, &planners, options.iterations));
            bar.inc(1);
            o
        })
        .collect();
    bar.finish_and_clear();
    let wall = started.elapsed();
    let skipped = outcomes.iter().filter(|o| o.is_none()).count();
    let outcomes: Vec<StressOutcome> = outcomes.into_iter().flatten().collect();
    let violations: Vec<&String> = outcomes.iter().flat_map(|o| &o.violations).collect();
    let mut md = String::new();
    md.push_str("# Stress sweep\n\n");
    md.push_str(&format!(
        "Command: `cargo run --release -p cnrrt-bench -- stress --problems {} --first-seed {} --iterations {}`\n\n",
        options.problems, options.first_seed, options.iterations
    ));
    let machine = provenance().replace("runs one at a time", "problems in parallel on all cores");
    md.push_str(&format!("Machine: {machine}\n\n"));
    md.push_str(&format!(
        "{} problems generated ({} skipped: the map had no valid endpoint under the margin), \
         {} planner runs, **{} broken invariants**; wall time {:.0} s on all cores.\n\n",
        outcomes.len(),
        skipped,
        outcomes.len() * planners.len(),
        violations.len(),
        wall.as_secs_f64()
    ));
    md.push_str(
        "Maps: the benchmark generator at 32, 64 and 96 cells a side (heights +0..12), \
         densities cycled, margins 0 / 1 / 2 / 3.5 cells; endpoints: two random free cells, \
         two random points strictly inside free cells, start = goal, a \
         convex corner as the start, or a goal walled in by a closed ring of obstacle cells \
         beyond the margin (unreachable unless the start is inside); masks for the learned planners: empty, everything, 10 % \
         random cells, or a band along the start–goal line. Invariants and the independent \
         grid search: `crates/cnrrt-bench/src/stress.rs`. A smaller slice runs in CI \
         (`crates/cnrrt-bench/tests/stress.rs`). Every planner runs under the paper profile \
         (with the iteration budget above), and every sampling planner again under the \
         practical profile (its own budgets, docs/decisions.md).\n\n",
    );
    md.push_str("| density | margin | problems | solvable (grid search) |");
    for (k, profile) in &planners {
        md.push_str(&format!(" {k} ({profile}) |"));
    }
    md.push_str("\n|---|---|---|---|");
    md.push_str(&"---|".repeat(planners.len()));
    md.push('\n');
    for density in DENSITIES {
        for margin in &options.margins {
            let rows: Vec<&StressOutcome> = outcomes
                .iter()
                .filter(|o| o.density == density && o.margin == *margin)
                .collect();
            let solvable = rows.iter().filter(|o| o.solvable).count();
            md.push_str(&format!(
                "| {} | {margin} | {} | {solvable} |",
                density_name(density),
                rows.len()
            ));
            for &k in &planners {
                let n = rows
                    .iter()
                    .filter(|o| o.solved.iter().any(|&(p, ok)| p == k && ok))
                    .count();
                md.push_str(&format!(" {n} |"));
            }
            md.push('\n');
        }
    }
    md.push_str("\nPlanner columns: problems on which the planner returned a (checked) path.\n\n");
    let solvable_total = outcomes.iter().filter(|o| o.solvable).count();
    md.push_str("| planner (profile) | solved / solvable | share |\n|---|---|---|\n");
    for &k in &planners {
        let n = outcomes
            .iter()
            .filter(|o| o.solvable && o.solved.iter().any(|&(p, ok)| p == k && ok))
            .count();
        md.push_str(&format!(
            "| {} ({}) | {n} / {solvable_total} | {:.2}% |\n",
            k.0,
            k.1,
            100.0 * n as f64 / solvable_total.max(1) as f64
        ));
    }
    md.push('\n');
    md.push_str("| endpoints | problems | solvable |\n|---|---|---|\n");
    for kind in ENDPOINTS {
        let rows: Vec<&StressOutcome> = outcomes.iter().filter(|o| o.endpoints == kind).collect();
        let solvable = rows.iter().filter(|o| o.solvable).count();
        md.push_str(&format!("| {kind} | {} | {solvable} |\n", rows.len()));
    }
    if !violations.is_empty() {
        md.push_str("\n## Broken invariants (first 50)\n\n");
        let listed = outcomes
            .iter()
            .flat_map(|o| o.violations.iter().map(move |v| (o.index, v)));
        for (index, v) in listed.take(50) {
            md.push_str(&format!("- problem {index}: {v}\n"));
        }
    }
    save(out, "stress.md", md)?;
    println!(
        "{} problems, {} broken invariants, {:.0} s; wrote {}",
        outcomes.len(),
        violations.len(),
        wall.as_secs_f64(),
        out.join("stress.md").display()
    );
    if violations.is_empty() {
        Ok(())
    } else {
        Err(format!("{} broken invariants; see stress.md", violations.len()).into())
    }
}

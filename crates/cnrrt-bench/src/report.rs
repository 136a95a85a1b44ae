//! What every experiment's report shares: the heading with its command and machine line, the
//! settings written from their values, the table cells, and writing the files under the
//! output folder.
use crate::Stat;
use std::path::{Path, PathBuf};

/// The machine and commit a table was made on.
pub fn provenance() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|s| s.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let commit = std::process::Command::new("git")
        .args(["rev-parse", "--short", "HEAD"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|| "unknown".into());
    format!("{cpu}, {cores} cores; commit {commit}; release build; runs one at a time")
}

/// A table cell of `mean ± std` scaled by `scale` (1e3: seconds as milliseconds), with
/// `digits` decimals; `–` when there were no values.
///
/// ```
/// use cnrrt_bench::{Stat, report::fmt_stat};
/// assert_eq!(fmt_stat(Stat::of([0.001, 0.003]), 1e3, 1), "2.0 ± 1.4");
/// assert_eq!(fmt_stat(None, 1e3, 1), "–");
/// ```
pub fn fmt_stat(s: Option<Stat>, scale: f64, digits: usize) -> String {
    s.map_or("–".into(), |v| {
        format!(
            "{:.*} ± {:.*}",
            digits,
            v.mean * scale,
            digits,
            v.std * scale
        )
    })
}

/// A table cell of one figure with `digits` decimals; `–` when there is none.
///
/// ```
/// use cnrrt_bench::report::fmt_value;
/// assert_eq!(fmt_value(Some(1.23456), 2), "1.23");
/// assert_eq!(fmt_value(None, 2), "–");
/// ```
pub fn fmt_value(v: Option<f64>, digits: usize) -> String {
    v.map_or("–".into(), |v| format!("{v:.digits$}"))
}

/// A share (a difference of success rates, say) as signed points with one decimal; a value
/// that rounds to zero prints as `+0.0`, never `-0.0`.
///
/// ```
/// use cnrrt_bench::report::fmt_points;
/// assert_eq!(fmt_points(-0.0284), "-2.8");
/// assert_eq!(fmt_points(-1e-18), "+0.0");
/// assert_eq!(fmt_points(0.009), "+0.9");
/// ```
pub fn fmt_points(share: f64) -> String {
    let points = 100.0 * share;
    let points = if points.abs() < 0.05 { 0.0 } else { points };
    format!("{points:+.1}")
}

/// A report file that could not be written.
#[derive(Debug, thiserror::Error)]
#[error("cannot write {}: {source}", path.display())]
pub struct WriteError {
    /// The file.
    pub path: PathBuf,
    /// Why.
    pub source: std::io::Error,
}

/// Writes `contents` to `out/name`, creating `out` first.
///
/// ```
/// let out = std::env::temp_dir().join(format!("cnrrt-bench-save-{}", std::process::id()));
/// cnrrt_bench::report::save(&out, "table.md", "| a |\n").unwrap();
/// assert_eq!(std::fs::read_to_string(out.join("table.md")).unwrap(), "| a |\n");
/// ```
pub fn save(out: &Path, name: &str, contents: impl AsRef<[u8]>) -> Result<(), WriteError> {
    let path = out.join(name);
    std::fs::create_dir_all(out)
        .and_then(|()| std::fs::write(&path, contents))
        .map_err(|source| WriteError { path, source })
}

/// A report's opening: `# title`, `Regenerate: {regenerate}.` (the command in backticks and
/// any note after it) and the machine line, as every table prints them.
///
/// ```
/// let md = cnrrt_bench::report::heading("Noise", "`cnrrt-bench noise`");
/// assert!(md.starts_with("# Noise\n\nRegenerate: `cnrrt-bench noise`.\n\nMachine: "));
/// assert!(md.ends_with(".  \n"));
/// ```
pub fn heading(title: &str, regenerate: &str) -> String {
    format!(
        "# {title}\n\nRegenerate: {regenerate}.\n\nMachine: {}.  \n",
        provenance()
    )
}

/// RRT* settings as a table prints them, written from the values (never a fixed string).
///
/// ```
/// let c = cnrrt::PlannerKind::ConvexNeuralRrtStar.paper_config();
/// let text = cnrrt_bench::report::config_text(&c);
/// assert!(text.starts_with("1000 iterations, η = 5, r_near = 7, goal bias 0.05"));
/// assert!(text.contains("early stop when the cost improves by less than 0.01 cells over 100 iterations"));
/// ```
pub fn config_text(c: &cnrrt::core::RrtStarConfig) -> String {
    let mut t = format!(
        "{} iterations, η = {}, r_near = {}, goal bias {}",
        c.max_iterations, c.step, c.radius, c.goal_bias
    );
    if let Some(g) = c.shrinking_radius {
        t += &format!(" (shrinking as {g:.1}·√(ln n / n))");
    }
    if let Some(e) = c.early_stop {
        t += &format!(
            ", early stop when the cost improves by less than {} cells over {} iterations",
            e.epsilon, e.window
        );
    }
    for (on, name) in [
        (c.shortcut, "shortcut"),
        (c.tighten, "tightening"),
        (c.extend_to_reachable, "reachable extension"),
    ] {
        if on {
            t += &format!(", {name}");
        }
    }
    if let Some(limit) = c.time_limit {
        t += &format!(", time limit {limit:?}");
    }
    t
}

/// The learned planners' sampling probabilities, written from the values.
///
/// ```
/// let text = cnrrt_bench::report::sampler_text(&cnrrt::SamplerOptions::default());
/// assert_eq!(text, "Neural α = 0.5; Convex-Neural α_explore = 0.2, α_pred = 0.5");
/// ```
pub fn sampler_text(s: &cnrrt::SamplerOptions) -> String {
    let mut t = format!(
        "Neural α = {}; Convex-Neural α_explore = {}, α_pred = {}",
        s.neural_alpha, s.alpha_explore, s.alpha_pred
    );
    if s.uniform_share > 0.0 {
        t += &format!(", uniform share {}", s.uniform_share);
    }
    if s.corner_jitter > 0.0 {
        t += &format!(", corner jitter {} cells", s.corner_jitter);
    }
    if let Some(after) = s.rescue_after {
        let region = match s.rescue_region {
            cnrrt::RescueRegion::Uniform => "uniform samples",
            cnrrt::RescueRegion::PathRegion => "Neural RRT*'s sampler on the predicted path region",
        };
        t += &format!(
            ", rescue after {after} iterations without a path ({} of the samples from {region})",
            s.rescue_share
        );
    }
    t
}

/// [`sampler_text`] plus Neural Informed RRT*'s Neural Connect, written from the values.
///
/// ```
/// let text = cnrrt_bench::report::guided_text(&cnrrt::PlanOptions::paper(0));
/// assert!(text.ends_with("Neural Informed RRT* with Neural Connect (up to 5 model runs)"));
/// ```
pub fn guided_text(g: &cnrrt::PlanOptions) -> String {
    let connect = match g.neural_connect {
        Some(c) => format!(
            "Neural Informed RRT* with Neural Connect (up to {} model runs)",
            c.runs
        ),
        None => "Neural Informed RRT* without Neural Connect".to_string(),
    };
    format!("{}; {connect}", sampler_text(&g.sampler_options()))
}

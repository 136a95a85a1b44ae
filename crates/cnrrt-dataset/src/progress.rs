//! The terminal progress bar of the workspace's long jobs: `cnrrt dataset` and the
//! cnrrt-bench experiments.
//!
//! It lives here, behind the default `progress` feature, because this crate is the one both
//! the `cnrrt` command and cnrrt-bench already depend on, and its [`build`](crate::build)
//! is such a long job; the planning crates stay free of terminal code.

/// A bar over `total` steps of `unit` (a plain word: `maps`, `runs`), drawn on stderr (and
/// hidden when stderr is not a terminal, so it never mixes with results written to stdout).
///
/// ```
/// let bar = cnrrt_dataset::progress_bar(3, "maps");
/// bar.inc(1);
/// bar.set_position(3);
/// assert_eq!((bar.position(), bar.length()), (3, Some(3)));
/// bar.finish_and_clear();
/// ```
pub fn progress_bar(total: usize, unit: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(total as u64);
    // A unit with template syntax in it keeps indicatif's default style: a bar is never
    // worth failing the job over.
    if let Ok(style) = indicatif::ProgressStyle::with_template(&format!(
        "{{elapsed_precise}} [{{bar:40}}] {{pos}}/{{len}} {unit} ({{eta}} left)"
    )) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

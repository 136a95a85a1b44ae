//! Small SVG charts for the results (line charts and heatmaps), with no font or plotting
//! dependency: text is left to the viewer's SVG renderer.
use cnrrt::picture::escape;
use std::fmt::Write;

/// One line of a line chart.
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// `(x, y)` points in order; non-finite `y` values break the line.
    pub points: Vec<(f64, f64)>,
    /// SVG colour.
    pub color: &'static str,
    /// Dashed (for reference lines such as the LTA* optimum).
    pub dashed: bool,
}

/// The series colours of the experiments' charts, in planner order; the last, grey, is for
/// reference lines.
pub const COLORS: [&str; 5] = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#555555"];

const W: f64 = 720.0;
const H: f64 = 440.0;
const LEFT: f64 = 70.0;
const RIGHT: f64 = 200.0;
const TOP: f64 = 40.0;
const BOTTOM: f64 = 50.0;

/// About five round tick values covering `[lo, hi]`.
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = (hi - lo).max(1e-9);
    let raw = span / 5.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| span / s <= 7.0)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() * step;
    (0..)
        .map(|i| first + i as f64 * step)
        .take_while(|v| *v <= hi + 1e-9 * span)
        .collect()
}

/// `v` with as many decimals as the tick spacing needs.
fn tick_label(v: f64, ticks: &[f64]) -> String {
    let step = ticks
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::MAX, f64::min);
    let decimals = if step.is_finite() && step > 0.0 {
        (-step.log10().floor()).max(0.0) as usize
    } else {
        1
    };
    format!("{v:.decimals$}")
}

/// A line chart of `series` as a standalone SVG document.
///
/// ```
/// use cnrrt_bench::plot::{line_chart, Series};
/// let s = Series { label: "a".into(), points: vec![(0.0, 1.0), (1.0, 2.0)], color: "red", dashed: false };
/// let svg = line_chart("t", "x", "y", &[s]);
/// assert!(svg.starts_with("<svg") && svg.contains("polyline"));
/// ```
pub fn line_chart(title: &str, x_label: &str, y_label: &str, series: &[Series]) -> String {
    let finite = series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|(x, y)| x.is_finite() && y.is_finite());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in finite {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if x0 > x1 {
        (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
    }
    let pad = ((y1 - y0) * 0.05).max(1e-6);
    let (y0, y1) = (y0 - pad, y1 + pad);
    let x1 = if x1 > x0 { x1 } else { x0 + 1.0 };
    let pw = W - LEFT - RIGHT;
    let ph = H - TOP - BOTTOM;
    let px = |x: f64| LEFT + (x - x0) / (x1 - x0) * pw;
    let py = |y: f64| TOP + ph - (y - y0) / (y1 - y0) * ph;
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" font-family="sans-serif" font-size="12"><rect width="100%" height="100%" fill="white"/>"#
    );
    let _ = write!(
        s,
        r#"<text x="{}" y="22" font-size="15" text-anchor="middle">{}</text>"#,
        LEFT + pw / 2.0,
        escape(title)
    );
    let _ = write!(
        s,
        r##"<rect x="{LEFT}" y="{TOP}" width="{pw}" height="{ph}" fill="none" stroke="#333"/>"##
    );
    let xt = ticks(x0, x1);
    for &t in &xt {
        let x = px(t);
        let _ = write!(
            s,
            r##"<line x1="{x}" y1="{}" x2="{x}" y2="{}" stroke="#ddd"/><text x="{x}" y="{}" text-anchor="middle">{}</text>"##,
            TOP,
            TOP + ph,
            TOP + ph + 16.0,
            tick_label(t, &xt)
        );
    }
    let yt = ticks(y0, y1);
    for &t in &yt {
        let y = py(t);
        let _ = write!(
            s,
            r##"<line x1="{LEFT}" y1="{y}" x2="{}" y2="{y}" stroke="#ddd"/><text x="{}" y="{}" text-anchor="end">{}</text>"##,
            LEFT + pw,
            LEFT - 6.0,
            y + 4.0,
            tick_label(t, &yt)
        );
    }
    let _ = write!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
        LEFT + pw / 2.0,
        H - 12.0,
        escape(x_label)
    );
    let _ = write!(
        s,
        r#"<text x="16" y="{}" text-anchor="middle" transform="rotate(-90 16 {})">{}</text>"#,
        TOP + ph / 2.0,
        TOP + ph / 2.0,
        escape(y_label)
    );
    for (i, ser) in series.iter().enumerate() {
        let dash = if ser.dashed {
            r#" stroke-dasharray="6 4""#
        } else {
            ""
        };
        let mut run: Vec<String> = Vec::new();
        let flush = |run: &mut Vec<String>, s: &mut String| {
            if run.len() > 1 {
                let _ = write!(
                    s,
                    r#"<polyline fill="none" stroke="{}" stroke-width="2"{dash} points="{}"/>"#,
                    ser.color,
                    run.join(" ")
                );
            }
            run.clear();
        };
        for &(x, y) in &ser.points {
            if x.is_finite() && y.is_finite() {
                run.push(format!("{:.1},{:.1}", px(x), py(y)));
            } else {
                flush(&mut run, &mut s);
            }
        }
        flush(&mut run, &mut s);
        let ly = TOP + 10.0 + 20.0 * i as f64;
        let lx = LEFT + pw + 12.0;
        let _ = write!(
            s,
            r#"<line x1="{lx}" y1="{ly}" x2="{}" y2="{ly}" stroke="{}" stroke-width="2"{dash}/><text x="{}" y="{}">{}</text>"#,
            lx + 24.0,
            ser.color,
            lx + 30.0,
            ly + 4.0,
            escape(&ser.label)
        );
    }
    s.push_str("</svg>\n");
    s
}

/// A heatmap: `values[row][col]` at `(xs[col], ys[row])`, coloured from low (light) to high
/// (dark), each cell labelled with `label(value)`; `None` cells are grey.
///
/// ```
/// use cnrrt_bench::plot::heatmap;
/// let svg = heatmap("t", "a", "b", &[0.1, 0.2], &[0.5], &[vec![Some(1.0), None]], |v| format!("{v:.0}"));
/// assert!(svg.contains("<rect") && svg.contains(">1<"));
/// ```
pub fn heatmap(
    title: &str,
    x_label: &str,
    y_label: &str,
    xs: &[f64],
    ys: &[f64],
    values: &[Vec<Option<f64>>],
    label: impl Fn(f64) -> String,
) -> String {
    let cell = 56.0;
    let (left, top) = (80.0, 44.0);
    let w = left + cell * xs.len() as f64 + 20.0;
    let h = top + cell * ys.len() as f64 + 50.0;
    let all: Vec<f64> = values
        .iter()
        .flatten()
        .flatten()
        .copied()
        .filter(|v| v.is_finite())
        .collect();
    let lo = all.iter().copied().fold(f64::MAX, f64::min);
    let hi = all.iter().copied().fold(f64::MIN, f64::max);
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="11"><rect width="100%" height="100%" fill="white"/>"#
    );
    let _ = write!(
        s,
        r#"<text x="{}" y="20" font-size="14" text-anchor="middle">{}</text>"#,
        w / 2.0,
        escape(title)
    );
    for (r, row) in values.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            let (x, y) = (left + c as f64 * cell, top + r as f64 * cell);
            let (fill, text) = match v {
                Some(v) if v.is_finite() => {
                    let t = if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
                    // light yellow (low) to dark blue (high)
                    let mix = |a: f64, b: f64| (a + (b - a) * t).round() as u8;
                    let rgb = (mix(255.0, 33.0), mix(247.0, 102.0), mix(188.0, 172.0));
                    let ink = if t > 0.55 { "white" } else { "black" };
                    (
                        format!("rgb({},{},{})", rgb.0, rgb.1, rgb.2),
                        format!(
                            r#"<text x="{}" y="{}" text-anchor="middle" fill="{ink}">{}</text>"#,
                            x + cell / 2.0,
                            y + cell / 2.0 + 4.0,
                            escape(&label(*v))
                        ),
                    )
                }
                _ => ("#ccc".to_string(), String::new()),
            };
            let _ = write!(
                s,
                r#"<rect x="{x}" y="{y}" width="{cell}" height="{cell}" fill="{fill}" stroke="white"/>{text}"#
            );
        }
    }
    for (c, x) in xs.iter().enumerate() {
        let _ = write!(
            s,
            r#"<text x="{}" y="{}" text-anchor="middle">{x}</text>"#,
            left + (c as f64 + 0.5) * cell,
            top + cell * ys.len() as f64 + 16.0
        );
    }
    for (r, y) in ys.iter().enumerate() {
        let _ = write!(
            s,
            r#"<text x="{}" y="{}" text-anchor="end">{y}</text>"#,
            left - 6.0,
            top + (r as f64 + 0.5) * cell + 4.0
        );
    }
    let _ = write!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
        left + cell * xs.len() as f64 / 2.0,
        h - 10.0,
        escape(x_label)
    );
    let _ = write!(
        s,
        r#"<text x="14" y="{}" text-anchor="middle" transform="rotate(-90 14 {})">{}</text>"#,
        top + cell * ys.len() as f64 / 2.0,
        top + cell * ys.len() as f64 / 2.0,
        escape(y_label)
    );
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_cover_the_range() {
        let t = ticks(0.0, 1000.0);
        assert_eq!(t, vec![0.0, 200.0, 400.0, 600.0, 800.0, 1000.0]);
        let t = ticks(251.3, 263.9);
        assert!(t.iter().all(|v| (251.3..=263.9).contains(v)) && t.len() >= 3);
    }

    #[test]
    fn tick_labels_have_the_decimals_the_spacing_needs() {
        let t = ticks(1.0, 1.3);
        let labels: Vec<String> = t.iter().map(|&v| tick_label(v, &t)).collect();
        let mut unique = labels.clone();
        unique.dedup();
        assert_eq!(unique.len(), labels.len(), "{labels:?}");
        assert_eq!(tick_label(400.0, &ticks(0.0, 1000.0)), "400");
    }

    #[test]
    fn non_finite_values_break_lines() {
        let s = Series {
            label: "x".into(),
            points: vec![
                (0.0, f64::INFINITY),
                (1.0, 2.0),
                (2.0, 1.0),
                (3.0, f64::NAN),
                (4.0, 1.0),
                (5.0, 0.5),
            ],
            color: "red",
            dashed: false,
        };
        let svg = line_chart("t", "x", "y", &[s]);
        assert_eq!(svg.matches("<polyline").count(), 2);
    }
}

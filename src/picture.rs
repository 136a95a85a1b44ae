//! Pictures of a plan (the paper's Figs. 4–8) as SVG: raw obstacles, the inflation margin,
//! convex corners, the predicted region and its corners, the sampling hull, the tree, the
//! path, start and goal, with a legend.
use crate::core::Point;
use crate::grid::{Mask, OccupancyGrid};
use std::fmt::Write;

/// What to draw; every layer but the map is optional.
///
/// ```
/// use cnrrt::picture::Picture;
/// use cnrrt::grid::OccupancyGrid;
/// use cnrrt::core::Point;
/// let raw = OccupancyGrid::from_ascii("....\n.##.\n....").unwrap();
/// let svg = Picture::new(&raw, &raw)
///     .path(&[Point::new(0.0, 0.0), Point::new(3.0, 0.0)])
///     .endpoints(Point::new(0.0, 0.0), Point::new(3.0, 0.0))
///     .title("example")
///     .to_svg();
/// assert!(svg.starts_with("<svg") && svg.contains("polyline"));
/// ```
#[derive(Clone, Debug)]
pub struct Picture<'a> {
    raw: &'a OccupancyGrid,
    planning: &'a OccupancyGrid,
    corners: Vec<Point>,
    mask: Option<&'a Mask>,
    predicted: Vec<Point>,
    hull: Vec<Point>,
    tree: &'a [[Point; 2]],
    path: &'a [Point],
    endpoints: Option<(Point, Point)>,
    title: String,
    scale: f64,
}

const LEGEND_WIDTH: f64 = 280.0;

impl<'a> Picture<'a> {
    /// A picture of `raw` and its planning grid `planning` (same size).
    pub fn new(raw: &'a OccupancyGrid, planning: &'a OccupancyGrid) -> Self {
        Self {
            raw,
            planning,
            corners: Vec::new(),
            mask: None,
            predicted: Vec::new(),
            hull: Vec::new(),
            tree: &[],
            path: &[],
            endpoints: None,
            title: String::new(),
            scale: 3.0,
        }
    }
    /// Convex corners (small red dots).
    pub fn corners(mut self, corners: Vec<Point>) -> Self {
        self.corners = corners;
        self
    }
    /// The predicted region (translucent yellow).
    pub fn mask(mut self, mask: &'a Mask) -> Self {
        self.mask = Some(mask);
        self
    }
    /// Predicted corners `C_p` (large red dots).
    pub fn predicted(mut self, predicted: Vec<Point>) -> Self {
        self.predicted = predicted;
        self
    }
    /// The sampling hull's vertices (orange outline).
    pub fn hull(mut self, hull: Vec<Point>) -> Self {
        self.hull = hull;
        self
    }
    /// The search tree's edges (thin blue).
    pub fn tree(mut self, tree: &'a [[Point; 2]]) -> Self {
        self.tree = tree;
        self
    }
    /// The final path (thick green).
    pub fn path(mut self, path: &'a [Point]) -> Self {
        self.path = path;
        self
    }
    /// Start (green disc) and goal (magenta disc).
    pub fn endpoints(mut self, start: Point, goal: Point) -> Self {
        self.endpoints = Some((start, goal));
        self
    }
    /// A caption above the legend.
    pub fn title(mut self, title: impl Into<String>) -> Self {
        self.title = title.into();
        self
    }
    /// Pixels per cell (3 by default).
    pub fn scale(mut self, scale: f64) -> Self {
        if scale.is_finite() && scale > 0.0 {
            self.scale = scale;
        }
        self
    }

    fn px(&self, p: &Point) -> (f64, f64) {
        ((p.x + 0.5) * self.scale, (p.y + 0.5) * self.scale)
    }

    /// `points` as an SVG `points` attribute value.
    fn points_attr(&self, points: &[Point]) -> String {
        let pts: Vec<String> = points
            .iter()
            .map(|p| {
                let (x, y) = self.px(p);
                format!("{x:.1},{y:.1}")
            })
            .collect();
        pts.join(" ")
    }

    /// Horizontal runs of cells where `f(row, col)` holds, as SVG rects.
    fn runs(&self, out: &mut String, fill: &str, f: impl Fn(usize, usize) -> bool) {
        let s = self.scale;
        let _ = write!(out, "<g fill=\"{fill}\" shape-rendering=\"crispEdges\">");
        for r in 0..self.raw.height() {
            let mut c = 0;
            while c < self.raw.width() {
                if f(r, c) {
                    let start = c;
                    while c < self.raw.width() && f(r, c) {
                        c += 1;
                    }
                    let _ = write!(
                        out,
                        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{s}\"/>",
                        start as f64 * s,
                        r as f64 * s,
                        (c - start) as f64 * s
                    );
                } else {
                    c += 1;
                }
            }
        }
        out.push_str("</g>\n");
    }

    /// The SVG document.
    pub fn to_svg(&self) -> String {
        let s = self.scale;
        let (w, h) = (self.raw.width() as f64 * s, self.raw.height() as f64 * s);
        let mut out = String::new();
        let _ = writeln!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" font-family=\"sans-serif\" font-size=\"13\">",
            w + LEGEND_WIDTH,
            h.max(260.0),
            w + LEGEND_WIDTH,
            h.max(260.0)
        );
        let _ = writeln!(
            out,
            "<rect width=\"{w}\" height=\"{h}\" fill=\"white\" stroke=\"#444\"/>"
        );
        if let Some(mask) = self.mask {
            self.runs(&mut out, "#ffd84d", |r, c| mask.get(r, c) == Some(true));
        }
        self.runs(&mut out, "#b8b8b8", |r, c| {
            self.planning.get(r, c) == Some(true) && self.raw.get(r, c) == Some(false)
        });
        self.runs(&mut out, "#1a1a1a", |r, c| self.raw.get(r, c) == Some(true));
        if self.hull.len() >= 2 {
            let pts = self.points_attr(&self.hull);
            let _ = writeln!(
                out,
                "<polygon points=\"{}\" fill=\"#ff8c00\" fill-opacity=\"0.08\" stroke=\"#ff8c00\" stroke-width=\"2\" stroke-dasharray=\"6 3\"/>",
                pts
            );
        }
        if !self.tree.is_empty() {
            out.push_str("<g stroke=\"#4a90d9\" stroke-width=\"0.6\" stroke-opacity=\"0.7\">");
            for [a, b] in self.tree {
                let ((x1, y1), (x2, y2)) = (self.px(a), self.px(b));
                let _ = write!(
                    out,
                    "<line x1=\"{x1:.1}\" y1=\"{y1:.1}\" x2=\"{x2:.1}\" y2=\"{y2:.1}\"/>"
                );
            }
            out.push_str("</g>\n");
        }
        let dots = |out: &mut String, pts: &[Point], r: f64, fill: &str| {
            let _ = write!(out, "<g fill=\"{fill}\">");
            for p in pts {
                let (x, y) = self.px(p);
                let _ = write!(out, "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"{r}\"/>");
            }
            out.push_str("</g>\n");
        };
        dots(&mut out, &self.corners, 0.45 * s, "#e0301e");
        dots(&mut out, &self.predicted, 1.1 * s, "#b00000");
        if self.path.len() >= 2 {
            let pts = self.points_attr(self.path);
            let _ = writeln!(
                out,
                "<polyline points=\"{}\" fill=\"none\" stroke=\"#00a651\" stroke-width=\"{:.1}\" stroke-linejoin=\"round\"/>",
                pts,
                s.max(2.0)
            );
        }
        if let Some((a, b)) = self.endpoints {
            dots(&mut out, &[a], 2.2 * s, "#00a651");
            dots(&mut out, &[b], 2.2 * s, "#d4008f");
        }
        // Legend.
        let lx = w + 12.0;
        let mut y = 22.0;
        if !self.title.is_empty() {
            let _ = writeln!(
                out,
                "<text x=\"{lx}\" y=\"{y}\" font-weight=\"bold\">{}</text>",
                escape(&self.title)
            );
            y += 24.0;
        }
        type Swatch = Box<dyn Fn(f64) -> String>;
        let square = move |fill: &'static str| -> Swatch {
            Box::new(move |y| {
                format!(
                    "<rect x=\"{lx}\" y=\"{}\" width=\"16\" height=\"12\" fill=\"{fill}\" stroke=\"#444\" stroke-width=\"0.5\"/>",
                    y - 6.0
                )
            })
        };
        let disc = move |r: f64, fill: &'static str| -> Swatch {
            Box::new(move |y| {
                format!(
                    "<circle cx=\"{}\" cy=\"{y}\" r=\"{r}\" fill=\"{fill}\"/>",
                    lx + 8.0
                )
            })
        };
        let line = move |style: &'static str| -> Swatch {
            Box::new(move |y| {
                format!(
                    "<line x1=\"{lx}\" y1=\"{y}\" x2=\"{}\" y2=\"{y}\" {style}/>",
                    lx + 16.0
                )
            })
        };
        let mut items: Vec<(Swatch, &str)> = vec![
            (square("#1a1a1a"), "obstacle"),
            (square("#b8b8b8"), "safety margin"),
        ];
        if self.mask.is_some() {
            items.push((square("#ffd84d"), "predicted region"));
        }
        if !self.corners.is_empty() {
            items.push((disc(2.0, "#e0301e"), "convex corner"));
        }
        if !self.predicted.is_empty() {
            items.push((disc(4.0, "#b00000"), "predicted corner"));
        }
        if self.hull.len() >= 2 {
            items.push((
                line("stroke=\"#ff8c00\" stroke-width=\"2\" stroke-dasharray=\"6 3\""),
                "sampling hull",
            ));
        }
        if !self.tree.is_empty() {
            items.push((line("stroke=\"#4a90d9\" stroke-width=\"1\""), "tree"));
        }
        if self.path.len() >= 2 {
            items.push((line("stroke=\"#00a651\" stroke-width=\"3\""), "path"));
        }
        if self.endpoints.is_some() {
            items.push((disc(5.0, "#00a651"), "start"));
            items.push((disc(5.0, "#d4008f"), "goal"));
        }
        for (swatch, label) in items {
            let _ = writeln!(
                out,
                "{}<text x=\"{}\" y=\"{}\">{label}</text>",
                swatch(y),
                lx + 26.0,
                y + 5.0
            );
            y += 22.0;
        }
        out.push_str("</svg>\n");
        out
    }
}

/// `text` made safe as SVG (XML) text content: `&`, `<` and `>` become entities. Not for
/// attribute values (quotes are kept).
///
/// ```
/// assert_eq!(cnrrt::picture::escape("a < b & c"), "a &lt; b &amp; c");
/// ```
pub fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The picture of one plan on its map: obstacles, margin, every convex corner, the tree and
/// the path; for a learned planner the region it followed, and for Convex-Neural RRT* also
/// the predicted corners and the hull they span with start and goal — all taken from the
/// [`Plan`](crate::Plan), never computed again.
///
/// ```
/// use cnrrt::{picture::plan_picture, Guidance, PlanOptions, PlannerKind};
/// use cnrrt::{PreparedMap, Query, grid::OccupancyGrid};
/// let raw = OccupancyGrid::from_fn(40, 30, |r, c| (15..25).contains(&c) && r < 20).unwrap();
/// let map = PreparedMap::new(raw, 1.0).unwrap();
/// let options = PlanOptions { record_tree: true, ..PlanOptions::paper(1) };
/// let query = Query::from_xy([3.0, 3.0], [36.0, 3.0]);
/// let plan = map.plan(PlannerKind::RrtStar, &query, Guidance::None, &options).unwrap();
/// let svg = plan_picture(&map, &plan).to_svg();
/// assert!(svg.contains("rrt-star") && svg.contains("<polyline"));
/// ```
pub fn plan_picture<'a>(map: &'a crate::PreparedMap, plan: &'a crate::Plan) -> Picture<'a> {
    let solution = &plan.solution;
    let outcome = if solution.is_success() {
        format!("length {:.1}", solution.length)
    } else {
        "no path".to_string()
    };
    let mut picture = Picture::new(map.raw(), map.planning())
        .corners(map.corners().iter().map(|c| c.point()).collect())
        .tree(&solution.tree)
        .path(&solution.path)
        .endpoints(plan.problem.start, plan.problem.goal)
        .title(format!("{}: {outcome}", plan.planner));
    if let Some(m) = &plan.mask {
        picture = picture.mask(m);
    }
    if let Some(parts) = &plan.partition {
        picture = picture
            .predicted(parts.predicted.clone())
            .hull(parts.hull.vertices().to_vec());
    }
    picture
}

/// Why an SVG could not be rendered to PNG.
#[cfg(feature = "png")]
#[derive(Debug, thiserror::Error)]
#[error("cannot render the picture to PNG: {0}")]
pub struct PngError(String);

/// Renders an SVG (such as [`Picture::to_svg`]'s) to PNG bytes at its own size.
///
/// Text needs a system font (Debian: `fonts-dejavu-core`); without one the PNG lacks the
/// title and legend words, the SVG never does.
///
/// ```
/// use cnrrt::picture::{Picture, svg_to_png};
/// use cnrrt::grid::OccupancyGrid;
/// let raw = OccupancyGrid::from_ascii("....\n.##.\n....").unwrap();
/// let png = svg_to_png(&Picture::new(&raw, &raw).to_svg()).unwrap();
/// assert_eq!(&png[1..4], b"PNG");
/// ```
#[cfg(feature = "png")]
pub fn svg_to_png(svg: &str) -> Result<Vec<u8>, PngError> {
    use resvg::{tiny_skia, usvg};
    use std::sync::{Arc, OnceLock};
    static FONTS: OnceLock<Arc<usvg::fontdb::Database>> = OnceLock::new();
    let fonts = FONTS.get_or_init(|| {
        let mut db = usvg::fontdb::Database::new();
        db.load_system_fonts();
        // usvg maps `sans-serif` to Arial, which Linux machines rarely have: use a family
        // that is installed.
        let installed: Vec<String> = db
            .faces()
            .flat_map(|f| f.families.iter().map(|(name, _)| name.clone()))
            .collect();
        let preferred = ["DejaVu Sans", "Liberation Sans", "Noto Sans", "FreeSans"];
        if let Some(family) = preferred
            .iter()
            .map(|p| p.to_string())
            .find(|p| installed.contains(p))
            .or_else(|| installed.first().cloned())
        {
            db.set_sans_serif_family(family);
        }
        Arc::new(db)
    });
    let options = usvg::Options {
        fontdb: fonts.clone(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options).map_err(|e| PngError(e.to_string()))?;
    let size = tree.size().to_int_size();
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height())
        .ok_or_else(|| PngError(format!("empty size {}x{}", size.width(), size.height())))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    pixmap.encode_png().map_err(|e| PngError(e.to_string()))
}

/// Writes `svg` to `path`: as PNG when the extension is `.png` (with the `png` feature),
/// as SVG otherwise.
pub fn write_picture(path: &std::path::Path, svg: &str) -> std::io::Result<()> {
    let is_png = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if is_png {
        #[cfg(feature = "png")]
        {
            let png = svg_to_png(svg).map_err(std::io::Error::other)?;
            return std::fs::write(path, png);
        }
        #[cfg(not(feature = "png"))]
        return Err(std::io::Error::other(
            "PNG output needs the `png` feature; write an .svg file instead",
        ));
    }
    std::fs::write(path, svg)
}

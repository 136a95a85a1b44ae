use super::{read_bytes, write_bytes};
use crate::{GridError, MAX_CELLS, MapError, MapErrorKind, OccupancyGrid};
use std::path::Path;

fn syntax(line: usize, message: impl Into<String>) -> MapErrorKind {
    MapErrorKind::Syntax {
        line,
        message: message.into(),
    }
}

/// Parses a Moving AI Lab `.map`: a header (`type octile`, `height H`, `width W`, `map`) then
/// `H` rows of `W` cells; `.` and `G` are free, `@`, `O`, `T`, `S` and `W` occupied.
///
/// ```
/// use cnrrt_grid::io::parse_movingai_map;
/// let g = parse_movingai_map(b"type octile\nheight 2\nwidth 3\nmap\n..@\nT.G\n").unwrap();
/// assert_eq!(g.to_ascii(), "..#\n#..\n");
/// assert!(parse_movingai_map(b"type octile\nheight 3\nwidth 3\nmap\n..@\n").is_err());
/// ```
pub fn parse_movingai_map(bytes: &[u8]) -> Result<OccupancyGrid, MapErrorKind> {
    let text = std::str::from_utf8(bytes).map_err(|e| {
        syntax(
            0,
            format!("not UTF-8 text ({e}); expected a Moving AI .map"),
        )
    })?;
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_end_matches('\r')));
    let (mut height, mut width, mut kind) = (None, None, None);
    loop {
        let Some((n, line)) = lines.next() else {
            return Err(syntax(
                0,
                "file ended before the `map` line; expected type, height, width, map",
            ));
        };
        let mut words = line.split_whitespace();
        match (words.next(), words.next(), words.next()) {
            (None, ..) => continue,
            (Some("map"), None, _) => break,
            (Some(key @ ("height" | "width")), Some(v), None) => {
                let v: usize = v
                    .parse()
                    .map_err(|_| syntax(n, format!("{key} {v:?} is not a whole number")))?;
                if key == "height" {
                    height = Some(v)
                } else {
                    width = Some(v)
                }
            }
            (Some("type"), Some(t), None) => kind = Some(t.to_string()),
            _ => {
                return Err(syntax(
                    n,
                    format!(
                        "unexpected header line {line:?}; expected `type octile`, `height N`, `width N` or `map`"
                    ),
                ));
            }
        }
    }
    if let Some(t) = kind.filter(|t| t != "octile") {
        return Err(MapErrorKind::Field {
            field: "type",
            message: format!("{t:?}; expected octile"),
        });
    }
    let height = height.ok_or(MapErrorKind::Field {
        field: "height",
        message: "missing".into(),
    })?;
    let width = width.ok_or(MapErrorKind::Field {
        field: "width",
        message: "missing".into(),
    })?;
    if width == 0 || height == 0 {
        return Err(GridError::Empty { width, height }.into());
    }
    if width.saturating_mul(height) > MAX_CELLS {
        return Err(GridError::TooLarge {
            width,
            height,
            max: MAX_CELLS,
        }
        .into());
    }
    let mut cells = Vec::with_capacity(width * height);
    let mut rows = 0;
    for (n, line) in lines {
        if rows == height {
            if line.trim().is_empty() {
                continue;
            }
            return Err(MapErrorKind::SizeMismatch {
                declared: format!("height {height}"),
                found: format!("more rows (line {n})"),
            });
        }
        let len = line.chars().count();
        if len != width {
            return Err(syntax(
                n,
                format!("row has {len} cells; expected width {width}"),
            ));
        }
        for (col, ch) in line.chars().enumerate() {
            cells.push(match ch {
                '.' | 'G' => false,
                '@' | 'O' | 'T' | 'S' | 'W' => true,
                other => {
                    return Err(syntax(
                        n,
                        format!(
                            "column {}: unknown cell {other:?}; expected one of . G @ O T S W",
                            col + 1
                        ),
                    ));
                }
            });
        }
        rows += 1;
    }
    if rows != height {
        return Err(MapErrorKind::SizeMismatch {
            declared: format!("height {height}"),
            found: format!("{rows} rows"),
        });
    }
    Ok(OccupancyGrid::from_cells(width, height, cells)?)
}

/// Loads a Moving AI `.map` file; see [`parse_movingai_map`].
pub fn load_movingai_map(path: impl AsRef<Path>) -> Result<OccupancyGrid, MapError> {
    let path = path.as_ref();
    let bytes = read_bytes(path)?;
    parse_movingai_map(&bytes).map_err(|k| MapError::new(path, k))
}

/// The `.map` text of a grid (`@` occupied, `.` free).
pub fn format_movingai_map(grid: &OccupancyGrid) -> String {
    let body = grid.to_ascii().replace('#', "@");
    format!(
        "type octile\nheight {}\nwidth {}\nmap\n{body}",
        grid.height(),
        grid.width()
    )
}

/// Writes a grid as a Moving AI `.map`.
pub fn save_movingai_map(grid: &OccupancyGrid, path: impl AsRef<Path>) -> Result<(), MapError> {
    write_bytes(path.as_ref(), format_movingai_map(grid).as_bytes())
}

/// One line of a Moving AI `.scen` file. `x` is the column and `y` the row.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ScenarioEntry {
    /// The difficulty bucket.
    pub bucket: u32,
    /// The map file name, as written.
    pub map: String,
    /// Map width the scenario was made for.
    pub width: usize,
    /// Map height the scenario was made for.
    pub height: usize,
    /// Start `(x, y)` = `(column, row)`.
    pub start: (usize, usize),
    /// Goal `(x, y)` = `(column, row)`.
    pub goal: (usize, usize),
    /// The optimal 8-connected (octile) length.
    pub optimal: f64,
}

/// Parses a `.scen` file: `version 1`, then one scenario per line, tab-separated
/// `bucket map width height startx starty goalx goaly optimal`.
///
/// ```
/// use cnrrt_grid::io::parse_scen;
/// let s = parse_scen(b"version 1\n0\tm.map\t8\t8\t1\t2\t3\t4\t2.82842712\n").unwrap();
/// assert_eq!(s[0].start, (1, 2));
/// assert!(parse_scen(b"version 1\n0\tm.map\t8\n").is_err());
/// ```
pub fn parse_scen(bytes: &[u8]) -> Result<Vec<ScenarioEntry>, MapErrorKind> {
    let text = std::str::from_utf8(bytes)
        .map_err(|e| syntax(0, format!("not UTF-8 text ({e}); expected a .scen file")))?;
    let mut out = Vec::new();
    let mut saw_version = false;
    for (i, line) in text.lines().enumerate() {
        let n = i + 1;
        let line = line.trim_end_matches('\r');
        if line.trim().is_empty() {
            continue;
        }
        if !saw_version {
            let mut w = line.split_whitespace();
            match (w.next(), w.next()) {
                (Some("version"), Some(v)) if v.parse::<f64>().is_ok() => {
                    saw_version = true;
                    continue;
                }
                _ => return Err(syntax(n, format!("{line:?}; expected `version 1` first"))),
            }
        }
        let mut fields: Vec<&str> = line.split('\t').collect();
        if fields.len() != 9 {
            fields = line.split_whitespace().collect();
        }
        if fields.len() != 9 {
            return Err(syntax(
                n,
                format!(
                    "{} fields; expected 9: bucket map width height startx starty goalx goaly optimal",
                    fields.len()
                ),
            ));
        }
        let int = |k: usize, name: &str| -> Result<usize, MapErrorKind> {
            fields[k]
                .trim()
                .parse()
                .map_err(|_| syntax(n, format!("{name} {:?} is not a whole number", fields[k])))
        };
        let optimal: f64 = fields[8]
            .trim()
            .parse()
            .map_err(|_| syntax(n, format!("optimal {:?} is not a number", fields[8])))?;
        if !optimal.is_finite() || optimal < 0.0 {
            return Err(syntax(
                n,
                format!("optimal {optimal} must be finite and >= 0"),
            ));
        }
        out.push(ScenarioEntry {
            bucket: u32::try_from(int(0, "bucket")?).map_err(|_| syntax(n, "bucket too large"))?,
            map: fields[1].trim().to_string(),
            width: int(2, "width")?,
            height: int(3, "height")?,
            start: (int(4, "startx")?, int(5, "starty")?),
            goal: (int(6, "goalx")?, int(7, "goaly")?),
            optimal,
        });
    }
    if !saw_version {
        return Err(syntax(0, "no `version` line; expected a .scen file"));
    }
    Ok(out)
}

/// Loads a `.scen` file; see [`parse_scen`].
pub fn load_scen(path: impl AsRef<Path>) -> Result<Vec<ScenarioEntry>, MapError> {
    let path = path.as_ref();
    let bytes = read_bytes(path)?;
    parse_scen(&bytes).map_err(|k| MapError::new(path, k))
}

/// The `.scen` text of some scenarios.
pub fn format_scen(entries: &[ScenarioEntry]) -> String {
    let mut s = String::from("version 1\n");
    for e in entries {
        s.push_str(&format!(
            "{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{:.8}\n",
            e.bucket, e.map, e.width, e.height, e.start.0, e.start.1, e.goal.0, e.goal.1, e.optimal
        ));
    }
    s
}

/// Writes a `.scen` file.
pub fn save_scen(entries: &[ScenarioEntry], path: impl AsRef<Path>) -> Result<(), MapError> {
    write_bytes(path.as_ref(), format_scen(entries).as_bytes())
}

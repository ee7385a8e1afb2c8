//! Map formats: MovingAI `.map` and `.scen`, and matrix text.
//!
//! Every parser returns the whole map or an error naming the line and what was expected;
//! it never panics and never returns half a map.

pub use crate::error::MapError;
use crate::grid::{Grid, MAX_SIDE};

/// Largest map text accepted (a 4096x4096 matrix with separators fits).
pub const MAX_TEXT_BYTES: usize = 40 * 1024 * 1024;

/// The map formats a user can read and write.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapFormat {
    /// MovingAI `.map`: a header, then `.` free and `@` blocked (the benchmark format).
    MovingAi,
    /// Matrix text: rows of `0` free and `1` blocked, as a MATLAB matrix is written.
    Matrix,
}

impl MapFormat {
    /// Reads a format name as the CLI takes it: `movingai` or `map`, `matrix` or `txt`.
    pub fn parse(s: &str) -> Result<Self, String> {
        match s {
            "movingai" | "map" => Ok(MapFormat::MovingAi),
            "matrix" | "txt" => Ok(MapFormat::Matrix),
            _ => Err(format!(
                "map format must be \"movingai\" or \"matrix\", got {s:?}"
            )),
        }
    }
}

fn check_text_size(text: &str) -> Result<(), MapError> {
    if text.len() > MAX_TEXT_BYTES {
        return Err(MapError::whole(format!(
            "map text is {} bytes; the largest accepted is {MAX_TEXT_BYTES} bytes",
            text.len()
        )));
    }
    Ok(())
}

/// Reads either format: MovingAI when the first non-blank line starts with `type`,
/// matrix text otherwise.
///
/// ```rust
/// use jpiaco::formats::map::parse_map;
///
/// let matrix = parse_map("0 1 0\n0 0 0\n").unwrap();
/// let movingai = parse_map("type octile\nheight 2\nwidth 3\nmap\n.@.\n...\n").unwrap();
/// assert_eq!(matrix, movingai);
/// assert_eq!((matrix.width(), matrix.height()), (3, 2));
/// assert!(!matrix.free(1, 0));
///
/// // A ragged row is refused, naming its line.
/// let err = parse_map("010\n01\n").unwrap_err();
/// assert_eq!(err.line, Some(2));
/// ```
pub fn parse_map(text: &str) -> Result<Grid, MapError> {
    let first = text.lines().map(str::trim).find(|l| !l.is_empty());
    match first {
        Some(l) if l.starts_with("type") => parse_movingai(text),
        _ => parse_matrix(text),
    }
}

/// Writes a map in the given format.
pub fn write_map(grid: &Grid, format: MapFormat) -> String {
    match format {
        MapFormat::MovingAi => write_movingai(grid),
        MapFormat::Matrix => write_matrix(grid),
    }
}

/// MovingAI `.map`: `type octile`, `height H`, `width W`, `map`, then H rows of W cells.
pub fn parse_movingai(text: &str) -> Result<Grid, MapError> {
    check_text_size(text)?;
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l.trim_end()));
    let mut width: Option<u32> = None;
    let mut height: Option<u32> = None;
    let mut saw_type = false;
    loop {
        let Some((n, line)) = lines.next() else {
            return Err(MapError::whole(
                "no \"map\" line: expected a header of \"type octile\", \"height H\", \"width W\", \"map\"",
            ));
        };
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let mut parts = line.split_whitespace();
        let key = parts.next().unwrap_or("");
        let value = parts.next();
        match (key, value) {
            ("type", Some(_)) => saw_type = true,
            ("height", Some(v)) => height = Some(parse_side(n, "height", v)?),
            ("width", Some(v)) => width = Some(parse_side(n, "width", v)?),
            ("map", None) => break,
            _ => {
                return Err(MapError::at(
                    n,
                    format!(
                        "unexpected header line {:?}: expected \"type octile\", \"height H\", \"width W\" or \"map\"",
                        clip(line)
                    ),
                ))
            }
        }
    }
    if !saw_type {
        return Err(MapError::whole("missing \"type octile\" header line"));
    }
    let w = width.ok_or_else(|| MapError::whole("missing \"width W\" header line"))?;
    let h = height.ok_or_else(|| MapError::whole("missing \"height H\" header line"))?;
    let mut cells = Vec::with_capacity(w as usize * h as usize);
    let mut rows = 0u32;
    for (n, line) in lines {
        if rows == h {
            if line.trim().is_empty() {
                continue;
            }
            return Err(MapError::at(
                n,
                format!("more than the {h} map rows the header declares"),
            ));
        }
        let mut count = 0u32;
        for (col, ch) in line.chars().enumerate() {
            let blocked = match ch {
                '.' | 'G' | 'S' => 0,
                '@' | 'O' | 'T' | 'W' => 1,
                _ => {
                    return Err(MapError::at(
                        n,
                        format!(
                            "column {}: unexpected {:?}; allowed: . G S (free), @ O T W (blocked)",
                            col + 1,
                            ch
                        ),
                    ))
                }
            };
            count += 1;
            if count > w {
                break;
            }
            cells.push(blocked);
        }
        if count != w {
            return Err(MapError::at(
                n,
                format!(
                    "row {} has {} cells, the header says width {w}",
                    rows + 1,
                    // Counting stops one past the width.
                    if count > w {
                        format!("more than {w}")
                    } else {
                        count.to_string()
                    }
                ),
            ));
        }
        rows += 1;
    }
    if rows != h {
        return Err(MapError::whole(format!(
            "the map has {rows} rows, the header says height {h}"
        )));
    }
    Grid::from_cells(w, h, cells).map_err(|e| MapError::whole(e.to_string()))
}

fn parse_side(line: usize, what: &str, v: &str) -> Result<u32, MapError> {
    match v.parse::<u32>() {
        Ok(n) if (1..=MAX_SIDE).contains(&n) => Ok(n),
        _ => Err(MapError::at(
            line,
            format!(
                "{what} must be an integer in 1..={MAX_SIDE}, got {:?}",
                clip(v)
            ),
        )),
    }
}

/// Shortens user text quoted in an error.
fn clip(s: &str) -> String {
    const MAX: usize = 40;
    if s.chars().count() <= MAX {
        s.to_string()
    } else {
        s.chars().take(MAX).collect::<String>() + "..."
    }
}

/// MovingAI `.map` text of `grid` (`type octile`, `.` free, `@` blocked), which
/// [`parse_movingai`] reads back to the same grid.
pub fn write_movingai(grid: &Grid) -> String {
    let mut out = format!(
        "type octile\nheight {}\nwidth {}\nmap\n",
        grid.height(),
        grid.width()
    );
    for row in grid.cells().chunks(grid.width() as usize) {
        out.extend(row.iter().map(|&c| if c == 0 { '.' } else { '@' }));
        out.push('\n');
    }
    out
}

/// Matrix text: one row per line, `0` or `.` free, `1`, `#` or `@` blocked, and `2` to `9` a
/// free cell with that traversal cost (terrain; `1` stays a wall, as in every matrix without
/// costs, so a cost-1 cell is `0`); cells may be separated by spaces, tabs, commas or
/// semicolons, and `[`/`]` are ignored (MATLAB style).
pub fn parse_matrix(text: &str) -> Result<Grid, MapError> {
    check_text_size(text)?;
    let mut width: Option<(u32, usize)> = None;
    let mut cells = Vec::new();
    // (cell, cost) of every cell with a cost above 1.
    let mut dear: Vec<(usize, u8)> = Vec::new();
    let mut rows = 0u32;
    for (i, line) in text.lines().enumerate() {
        let n = i + 1;
        let mut count = 0u32;
        for (col, ch) in line.chars().enumerate() {
            let blocked = match ch {
                '0' | '.' => 0,
                '1' | '#' | '@' => 1,
                '2'..='9' => {
                    dear.push((cells.len(), ch as u8 - b'0'));
                    0
                }
                ' ' | '\t' | ',' | ';' | '[' | ']' | '\r' => continue,
                _ => {
                    return Err(MapError::at(
                        n,
                        format!(
                            "column {}: unexpected {:?}; allowed: 0 . (free), 1 # @ (blocked), 2 to 9 (free, that cost), separated by nothing, spaces or commas",
                            col + 1,
                            ch
                        ),
                    ))
                }
            };
            count += 1;
            if count > MAX_SIDE {
                return Err(MapError::at(
                    n,
                    format!("more than {MAX_SIDE} cells in a row"),
                ));
            }
            cells.push(blocked);
        }
        if count == 0 {
            continue;
        }
        match width {
            None => width = Some((count, n)),
            Some((w, first)) if w != count => {
                return Err(MapError::at(
                    n,
                    format!("row has {count} cells, but the first row (line {first}) has {w}"),
                ))
            }
            _ => {}
        }
        rows += 1;
        if rows > MAX_SIDE {
            return Err(MapError::at(n, format!("more than {MAX_SIDE} rows")));
        }
    }
    let Some((w, _)) = width else {
        return Err(MapError::whole(
            "no cells found: expected rows of 0 (free) and 1 (blocked)",
        ));
    };
    let mut grid = Grid::from_cells(w, rows, cells).map_err(|e| MapError::whole(e.to_string()))?;
    for (i, cost) in dear {
        let (x, y) = grid.coords(i as u32);
        grid.set_cost(x, y, cost)
            .map_err(|e| MapError::whole(e.to_string()))?;
    }
    Ok(grid)
}

/// Matrix text of `grid` (`0` free, `1` blocked, `2` to `9` a free cell of that cost, no
/// separators), which [`parse_matrix`] reads back to the same grid (a blocked cell's cost
/// is not kept: a wall is a wall).
pub fn write_matrix(grid: &Grid) -> String {
    let mut out = String::with_capacity(grid.len() + grid.height() as usize);
    for (y, row) in grid.cells().chunks(grid.width() as usize).enumerate() {
        out.extend(row.iter().enumerate().map(|(x, &c)| match c {
            0 => match grid.cost(grid.index(x as u32, y as u32)) {
                1 => '0',
                k => (b'0' + k) as char,
            },
            _ => '1',
        }));
        out.push('\n');
    }
    out
}

/// One row of a MovingAI `.scen` file.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// Difficulty bucket (`optimal / SCEN_BUCKET_LENGTH` in MovingAI's files).
    pub bucket: u32,
    /// Name of the map file the row belongs to.
    pub map: String,
    /// Map width the row was made for.
    pub width: u32,
    /// Map height the row was made for.
    pub height: u32,
    /// Start x.
    pub sx: u32,
    /// Start y.
    pub sy: u32,
    /// Goal x.
    pub gx: u32,
    /// Goal y.
    pub gy: u32,
    /// The optimal length, which a search's result is checked against.
    pub optimal: f64,
}

/// `.scen`: a `version` line, then `bucket map width height sx sy gx gy optimal_length`.
pub fn parse_scen(text: &str) -> Result<Vec<Scenario>, MapError> {
    check_text_size(text)?;
    let mut out = Vec::new();
    let mut saw_version = false;
    for (i, line) in text.lines().enumerate() {
        let n = i + 1;
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        if !saw_version {
            if line.starts_with("version") {
                saw_version = true;
                continue;
            }
            return Err(MapError::at(
                n,
                "expected a \"version\" line first".to_string(),
            ));
        }
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() < 9 {
            return Err(MapError::at(
                n,
                format!(
                    "expected 9 fields (bucket map width height sx sy gx gy optimal_length), found {}",
                    f.len()
                ),
            ));
        }
        // A map name with spaces leaves more than nine fields: the name is the middle.
        let tail = &f[f.len() - 7..];
        let int = |k: usize, name: &str| -> Result<u32, MapError> {
            tail[k].parse::<u32>().map_err(|_| {
                MapError::at(
                    n,
                    format!(
                        "{name} must be a non-negative integer, got {:?}",
                        clip(tail[k])
                    ),
                )
            })
        };
        let bucket = f[0].parse::<u32>().map_err(|_| {
            MapError::at(
                n,
                format!(
                    "bucket must be a non-negative integer, got {:?}",
                    clip(f[0])
                ),
            )
        })?;
        let optimal = tail[6]
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite() && *v >= 0.0)
            .ok_or_else(|| {
                MapError::at(
                    n,
                    format!(
                        "optimal_length must be a non-negative number, got {:?}",
                        clip(tail[6])
                    ),
                )
            })?;
        out.push(Scenario {
            bucket,
            map: f[1..f.len() - 7].join(" "),
            width: int(0, "width")?,
            height: int(1, "height")?,
            sx: int(2, "sx")?,
            sy: int(3, "sy")?,
            gx: int(4, "gx")?,
            gy: int(5, "gy")?,
            optimal,
        });
    }
    if !saw_version {
        return Err(MapError::whole(
            "empty scenario file: expected a \"version\" line and rows",
        ));
    }
    Ok(out)
}

/// MovingAI groups scenarios into buckets by optimal length: bucket `optimal / 4`.
pub const SCEN_BUCKET_LENGTH: f64 = 4.0;

/// Decimals of the optimal length in a written `.scen`, as in MovingAI's files.
pub const SCEN_LENGTH_DECIMALS: usize = 8;

/// `.scen` text of `rows`: the `version 1` line, then one tab-separated row each.
pub fn write_scen(rows: &[Scenario]) -> String {
    let mut out = String::from("version 1\n");
    for r in rows {
        out.push_str(&format!(
            "{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{:.prec$}\n",
            r.bucket,
            r.map,
            r.width,
            r.height,
            r.sx,
            r.sy,
            r.gx,
            r.gy,
            r.optimal,
            prec = SCEN_LENGTH_DECIMALS
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const SMALL: &str = "type octile\nheight 2\nwidth 3\nmap\n.@T\nGS.\n";

    #[test]
    fn movingai_round_trip() {
        let g = parse_movingai(SMALL).unwrap();
        assert_eq!((g.width(), g.height()), (3, 2));
        assert_eq!(g.cells(), &[0, 1, 1, 0, 0, 0]);
        let again = parse_map(&write_movingai(&g)).unwrap();
        assert_eq!(again, g);
    }

    #[test]
    fn matrix_round_trip_and_separators() {
        let g = parse_matrix("0 1 0\n1,0,0\n").unwrap();
        assert_eq!(g.cells(), &[0, 1, 0, 1, 0, 0]);
        assert_eq!(parse_map(&write_matrix(&g)).unwrap(), g);
        let g2 = parse_matrix("[0 1 0;\n 1 0 0]\r\n").unwrap();
        assert_eq!(g2, g);
        let g3 = parse_matrix(".#.\n@..\n").unwrap();
        assert_eq!(g3, g);
    }

    #[test]
    fn movingai_errors_name_the_line() {
        let e = parse_movingai("type octile\nheight 2\nwidth 3\nmap\n.@T\nGX.\n").unwrap_err();
        assert_eq!(e.line, Some(6));
        assert!(e.message.contains("'X'"), "{e}");
        let e = parse_movingai("type octile\nheight 2\nwidth 3\nmap\n.@\nGS.\n").unwrap_err();
        assert_eq!(e.line, Some(5));
        let e = parse_movingai("type octile\nheight 3\nwidth 3\nmap\n...\n...\n").unwrap_err();
        assert!(e.message.contains("2 rows"), "{e}");
        let e = parse_movingai("type octile\nheight x\nwidth 3\nmap\n").unwrap_err();
        assert_eq!(e.line, Some(2));
        let e = parse_movingai("type octile\nheight 99999\nwidth 3\nmap\n").unwrap_err();
        assert!(e.message.contains("1..=4096"), "{e}");
        let e = parse_movingai("type octile\nwidth 3\nmap\n...\n").unwrap_err();
        assert!(e.message.contains("height"), "{e}");
        let e = parse_movingai("type octile\nheight 1\nwidth 3\nmap\n...\n...\n").unwrap_err();
        assert_eq!(e.line, Some(6));
    }

    #[test]
    fn matrix_errors_name_the_line() {
        let e = parse_matrix("000\n00\n").unwrap_err();
        assert_eq!(e.line, Some(2));
        let e = parse_matrix("000\n0x0\n").unwrap_err();
        assert_eq!(e.line, Some(2));
        assert!(e.message.contains("column 2"), "{e}");
        assert!(parse_matrix("").is_err());
        assert!(parse_matrix("\n  \n").is_err());
    }

    #[test]
    fn scen_rows() {
        let s = parse_scen("version 1\n0\tmaps/a.map\t49\t49\t1\t11\t1\t12\t1\n").unwrap();
        assert_eq!(s.len(), 1);
        assert_eq!((s[0].sx, s[0].sy, s[0].gx, s[0].gy), (1, 11, 1, 12));
        assert_eq!(s[0].map, "maps/a.map");
        let s = parse_scen("version 1\n0 my map.map 4 4 0 0 1 1 1.41421\n").unwrap();
        assert_eq!(s[0].map, "my map.map");
        let e = parse_scen("version 1\n0 a 4 4 0 0 1\n").unwrap_err();
        assert_eq!(e.line, Some(2));
        let e = parse_scen("version 1\n0 a 4 4 0 -1 1 1 2\n").unwrap_err();
        assert!(e.message.contains("sy"), "{e}");
        assert!(parse_scen("0 a 4 4 0 0 1 1 2\n").is_err());
    }

    #[test]
    fn written_scen_parses_back_to_the_same_rows() {
        let rows = vec![
            Scenario {
                bucket: 0,
                map: "maps/a map.map".into(),
                width: 4,
                height: 3,
                sx: 0,
                sy: 0,
                gx: 3,
                gy: 2,
                optimal: 3.5,
            },
            Scenario {
                bucket: 1,
                map: "b.map".into(),
                width: 4,
                height: 3,
                sx: 3,
                sy: 2,
                gx: 0,
                gy: 1,
                optimal: 4.0,
            },
        ];
        assert_eq!(parse_scen(&write_scen(&rows)).unwrap(), rows);
        assert_eq!(parse_scen(&write_scen(&[])).unwrap(), vec![]);
    }

    /// Digits 2 to 9 are free cells of that cost; `1` stays a wall; the writer gives the
    /// text back, and a map without costs is written as before.
    #[test]
    fn matrix_costs_read_and_write_back() {
        let g = parse_matrix("0 3 0\n0 1 9\n").unwrap();
        assert_eq!(g.cost(1), 3);
        assert!(!g.free(1, 1));
        assert_eq!(g.cost(g.index(2, 1)), 9);
        assert!(!g.uniform());
        assert_eq!(write_matrix(&g), "030\n019\n");
        assert_eq!(parse_matrix(&write_matrix(&g)).unwrap(), g);
        let plain = parse_matrix("010\n000\n").unwrap();
        assert!(plain.uniform());
        assert_eq!(write_matrix(&plain), "010\n000\n");
    }
}

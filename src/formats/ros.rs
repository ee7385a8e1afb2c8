//! ROS `map_server` maps: the YAML file and the PGM image it names, read as nav2's map server reads them.
//!
//! A map is two files: a YAML file (`image`, `resolution`, `origin`, `negate`,
//! `occupied_thresh`, `free_thresh`, optional `mode`) and a grey image. Each pixel's
//! brightness `shade` (0 black to 1 white) becomes an occupancy `occ = 1 - shade` (`shade`
//! with `negate: 1`), and, as nav2's `map_io` does:
//!
//! - `trinary` (the default): `occ > occupied_thresh` is occupied, `occ < free_thresh` free,
//!   anything else unknown;
//! - `scale`: the same two thresholds, and between them a cell is free (an occupancy between
//!   0 and 100, which nav2's static layer, with its default `trinary_costmap`, reads as free);
//! - `raw`: the pixel value itself (0 to 255) is the occupancy: 100 and more occupied (nav2's
//!   default `lethal_threshold`), 0 to 99 free, above 100 (nav2 keeps only 0 to 100) unknown.
//!
//! Unknown cells are walls unless the caller says otherwise ([`Unknown`]). The image's top row
//! is the map's top row (row 0 of the grid), and the image's bottom-left pixel sits at
//! `origin` (x, y in metres; its yaw is kept but, as in most of ROS, not applied), so cell
//! `(col, row)`'s centre is `origin + (col + 0.5, height - 1 - row + 0.5) * resolution`.
//!
//! The image is PGM, binary (`P5`) or plain (`P2`), 8 or 16 bits a sample; the page decodes
//! PNG itself and hands the grey values over ([`GreyImage::new`]). PGM is read here by hand:
//! its header is four tokens and its raster a byte or two a pixel, which an image library
//! would add hundreds of kilobytes to the page's wasm to do.

use crate::error::MapError;
use crate::grid::{Grid, MAX_SIDE};
use yaml_rust2::{Yaml, YamlLoader};

/// The resolution of a ROS map saved from a map that has none (the CLI's `convert`, the
/// page's "Download ROS map"): 5 cm a cell, the usual SLAM grid.
pub const DEFAULT_RESOLUTION_M: f64 = 0.05;
/// The largest YAML text read, in bytes (a map's YAML is a few lines).
pub const MAX_YAML_BYTES: usize = 64 * 1024;

/// The thresholds `jpiaco` writes (ROS's `map_saver` defaults): an unknown pixel written as 205
/// (occupancy 0.196...) reads back unknown, not free.
pub const SAVED_OCCUPIED_THRESH: f64 = 0.65;
/// See [`SAVED_OCCUPIED_THRESH`].
pub const SAVED_FREE_THRESH: f64 = 0.196;
/// The grey values `jpiaco` writes for a free and an occupied cell (`map_saver`'s).
pub const SAVED_FREE: u8 = 254;
/// See [`SAVED_FREE`].
pub const SAVED_OCCUPIED: u8 = 0;
/// The lowest raw occupancy that is a wall in `raw` mode (nav2's `lethal_threshold`).
pub const RAW_LETHAL: u16 = 100;

/// How pixel values become occupancy (`mode` in the YAML).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RosMode {
    /// Occupied, free or unknown by the two thresholds.
    Trinary,
    /// The thresholds, with the values between them free (an occupancy of 1 to 99).
    Scale,
    /// The pixel value is the occupancy.
    Raw,
}

impl RosMode {
    /// The YAML's names of the modes, in [`RosMode`] order.
    pub const NAMES: [&'static str; 3] = ["trinary", "scale", "raw"];

    /// The mode's name in the YAML.
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }

    fn from_name(s: &str) -> Option<RosMode> {
        [RosMode::Trinary, RosMode::Scale, RosMode::Raw]
            .into_iter()
            .find(|m| m.name() == s)
    }
}

/// What an unknown cell is to the planner.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Unknown {
    /// A wall (the default: a robot does not plan through what its map has not seen).
    #[default]
    Blocked,
    /// Free.
    Free,
}

impl Unknown {
    /// Reads `blocked` or `free`, as the CLI's `--unknown` takes it.
    pub fn parse(s: &str) -> Result<Unknown, String> {
        match s {
            "blocked" => Ok(Unknown::Blocked),
            "free" => Ok(Unknown::Free),
            _ => Err(format!(
                "unknown cells must be \"blocked\" or \"free\", got {s:?}"
            )),
        }
    }
}

/// A map's YAML: where its image is and what its pixels mean.
#[derive(Clone, Debug, PartialEq)]
pub struct RosMapMeta {
    /// The image's path as written (relative to the YAML file's folder unless absolute).
    pub image: String,
    /// Metres per cell (positive).
    pub resolution: f64,
    /// The bottom-left pixel's pose: x and y in metres, yaw in radians.
    pub origin: [f64; 3],
    /// Whether white means occupied.
    pub negate: bool,
    /// Occupancy above which a pixel is occupied, in [0, 1].
    pub occupied_thresh: f64,
    /// Occupancy below which a pixel is free, in [0, 1], at most `occupied_thresh`.
    pub free_thresh: f64,
    /// How pixel values become occupancy.
    pub mode: RosMode,
}

/// A grey image: the map's pixels, row by row from the top.
#[derive(Clone, Debug, PartialEq)]
pub struct GreyImage {
    width: u32,
    height: u32,
    /// The value of white (255 for 8 bits a sample).
    maxval: u16,
    pixels: Vec<u16>,
}

impl GreyImage {
    /// An image from its pixels (row-major from the top, each in `0..=maxval`): what a PGM
    /// holds, or a PNG the page decoded. Refused, naming what is wrong, on a size out of
    /// `1..=MAX_SIDE` a side, a pixel count that is not `width * height`, or a value over
    /// `maxval`.
    pub fn new(width: u32, height: u32, maxval: u16, pixels: Vec<u16>) -> Result<Self, MapError> {
        check_side("width", width)?;
        check_side("height", height)?;
        if maxval == 0 {
            return Err(MapError::whole(
                "the image's maximum grey value must be 1 or more",
            ));
        }
        let want = width as usize * height as usize;
        if pixels.len() != want {
            return Err(MapError::whole(format!(
                "a {width}x{height} image has {want} pixels, got {}",
                pixels.len()
            )));
        }
        if let Some(i) = pixels.iter().position(|&p| p > maxval) {
            return Err(MapError::whole(format!(
                "pixel {} (row {}, column {}) is {}, over the image's maximum {maxval}",
                i + 1,
                i / width as usize + 1,
                i % width as usize + 1,
                pixels[i]
            )));
        }
        Ok(GreyImage {
            width,
            height,
            maxval,
            pixels,
        })
    }

    /// Columns.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Rows.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The value of white.
    pub fn maxval(&self) -> u16 {
        self.maxval
    }

    /// The pixels, row-major from the top.
    pub fn pixels(&self) -> &[u16] {
        &self.pixels
    }
}

/// A pixel's meaning in the map.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Occupancy {
    /// Free space.
    Free,
    /// A wall.
    Occupied,
    /// Not seen.
    Unknown,
}

/// A ROS map read: the grid the planner runs on, and what places it in the world.
#[derive(Clone, Debug, PartialEq)]
pub struct RosMap {
    /// Occupied cells blocked, unknown ones as asked ([`Unknown`]).
    pub grid: Grid,
    /// The YAML it came with.
    pub meta: RosMapMeta,
    /// How many cells were unknown.
    pub unknown_cells: usize,
}

impl RosMap {
    /// Cell `(col, row)`'s centre in metres (the yaw of `origin` not applied).
    pub fn world(&self, col: u32, row: u32) -> [f64; 2] {
        self.meta
            .placement()
            .cell_centre(self.grid.height(), col, row)
    }
}

/// Where a map's cells sit in the world: the part of a ROS map's YAML a path in metres needs.
/// A share link and a run report carry it, so a reopened ROS map keeps its metres.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Placement {
    /// Metres per cell (positive and finite).
    pub resolution: f64,
    /// The bottom-left cell's corner: x and y in metres, yaw in radians (kept, not applied).
    pub origin: [f64; 3],
}

impl Placement {
    /// A placement, refused unless the resolution is a finite number above 0 and the origin
    /// three finite numbers.
    pub fn new(resolution: f64, origin: [f64; 3]) -> Result<Placement, String> {
        if !(resolution.is_finite() && resolution > 0.0) {
            return Err(format!(
                "the resolution must be a number of metres per cell above 0, got {resolution}"
            ));
        }
        if !origin.iter().all(|v| v.is_finite()) {
            return Err(format!(
                "the origin must be [x, y, yaw], three finite numbers, got {origin:?}"
            ));
        }
        Ok(Placement { resolution, origin })
    }

    /// The centre of cell `(col, row)` of a map `rows` high, in metres:
    /// `origin + (col + 0.5, rows - 1 - row + 0.5) * resolution` (the image's bottom-left
    /// pixel sits at `origin`; its yaw is not applied).
    pub fn cell_centre(&self, rows: u32, col: u32, row: u32) -> [f64; 2] {
        let r = self.resolution;
        [
            self.origin[0] + (col as f64 + 0.5) * r,
            self.origin[1] + ((rows - 1 - row) as f64 + 0.5) * r,
        ]
    }

    /// One `[x, y, yaw]` per cell of `path` on `grid`: the cell's centre in metres and the
    /// heading, in radians counter-clockwise from the map's x axis, of the step out of it
    /// (the last cell keeps the heading it was entered by; a path of one cell has yaw 0).
    pub fn poses(&self, grid: &Grid, path: &[u32]) -> Vec<[f64; 3]> {
        // A row down the image is a step to -y in the world.
        let yaw = |a: u32, b: u32| {
            let ((ax, ay), (bx, by)) = (grid.coords(a), grid.coords(b));
            (ay as f64 - by as f64).atan2(bx as f64 - ax as f64)
        };
        let mut last = 0.0;
        path.iter()
            .enumerate()
            .map(|(k, &c)| {
                if let Some(&next) = path.get(k + 1) {
                    last = yaw(c, next);
                }
                let (x, y) = grid.coords(c);
                let [wx, wy] = self.cell_centre(grid.height(), x, y);
                [wx, wy, last]
            })
            .collect()
    }
}

impl RosMapMeta {
    /// Its resolution and origin.
    pub fn placement(&self) -> Placement {
        Placement {
            resolution: self.resolution,
            origin: self.origin,
        }
    }
}

fn check_side(what: &str, side: u32) -> Result<(), MapError> {
    if (1..=MAX_SIDE).contains(&side) {
        Ok(())
    } else {
        Err(MapError::whole(format!(
            "the image's {what} is {side}; each side must be in 1..={MAX_SIDE}"
        )))
    }
}

/// Reads a map's YAML, refusing, with the key (and line) at fault, a missing or wrong
/// required key: `image`, `resolution` (> 0), `origin` (`[x, y, yaw]`), `negate` (0 or 1),
/// `occupied_thresh` and `free_thresh` (in [0, 1], free at most occupied); `mode` is
/// optional (`trinary`, `scale` or `raw`). Other keys are left alone, as `map_server` does.
///
/// ```rust
/// use jpiaco::formats::ros::{parse_ros_yaml, RosMode};
///
/// let meta = parse_ros_yaml(
///     "image: lab.pgm\nresolution: 0.05\norigin: [-10.0, -5.5, 0.0]\n\
///      negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
/// )
/// .unwrap();
/// assert_eq!(meta.image, "lab.pgm");
/// assert_eq!(meta.origin, [-10.0, -5.5, 0.0]);
/// assert_eq!(meta.mode, RosMode::Trinary);
/// let e = parse_ros_yaml("image: lab.pgm\nresolution: -1\n").unwrap_err();
/// assert!(e.message.contains("resolution"));
/// ```
pub fn parse_ros_yaml(text: &str) -> Result<RosMapMeta, MapError> {
    if text.len() > MAX_YAML_BYTES {
        return Err(MapError::whole(format!(
            "the map's YAML is {} bytes; the largest accepted is {MAX_YAML_BYTES}",
            text.len()
        )));
    }
    let docs = YamlLoader::load_from_str(text).map_err(|e| {
        // Its lines count from 1; an error at the end of the text is past its last line.
        let line = e.marker().line().clamp(1, text.lines().count().max(1));
        MapError::at(line, format!("not YAML: {}", e.info()))
    })?;
    let doc = match docs.first() {
        Some(d @ Yaml::Hash(_)) => d,
        _ => {
            return Err(MapError::whole(
                "a map's YAML must be a mapping of keys (image, resolution, origin, negate, occupied_thresh, free_thresh)",
            ))
        }
    };
    let line = |key: &str| line_of(text, key);
    let key = |k: &str| {
        match &doc[k] {
        Yaml::BadValue => Err(MapError::whole(format!(
            "the map's YAML has no \"{k}\" (a ROS map names image, resolution, origin, negate, occupied_thresh and free_thresh)"
        ))),
        v => Ok(v),
    }
    };
    let bad = |k: &str, what: String| match line(k) {
        Some(l) => MapError::at(l, format!("{k}: {what}")),
        None => MapError::whole(format!("{k}: {what}")),
    };
    let image = match key("image")? {
        Yaml::String(s) if !s.trim().is_empty() => s.trim().to_string(),
        v => {
            return Err(bad(
                "image",
                format!("must be the image file's name, got {}", shown(v)),
            ))
        }
    };
    let resolution = number(key("resolution")?)
        .filter(|r| r.is_finite() && *r > 0.0)
        .ok_or_else(|| {
            bad(
                "resolution",
                format!(
                    "must be a number of metres per cell above 0, got {}",
                    shown(&doc["resolution"])
                ),
            )
        })?;
    let origin = match key("origin")? {
        Yaml::Array(a) if a.len() == 3 => {
            let xs: Vec<f64> = a
                .iter()
                .filter_map(number)
                .filter(|x| x.is_finite())
                .collect();
            <[f64; 3]>::try_from(xs).ok()
        }
        _ => None,
    }
    .ok_or_else(|| {
        bad(
            "origin",
            format!(
                "must be [x, y, yaw], three numbers, got {}",
                shown(&doc["origin"])
            ),
        )
    })?;
    let negate = match key("negate")? {
        Yaml::Integer(0) | Yaml::Boolean(false) => false,
        Yaml::Integer(1) | Yaml::Boolean(true) => true,
        v => return Err(bad("negate", format!("must be 0 or 1, got {}", shown(v)))),
    };
    let thresh = |k: &str| -> Result<f64, MapError> {
        number(key(k)?)
            .filter(|t| (0.0..=1.0).contains(t))
            .ok_or_else(|| {
                bad(
                    k,
                    format!("must be a number in [0, 1], got {}", shown(&doc[k])),
                )
            })
    };
    let occupied_thresh = thresh("occupied_thresh")?;
    let free_thresh = thresh("free_thresh")?;
    if free_thresh > occupied_thresh {
        return Err(bad(
            "free_thresh",
            format!("{free_thresh} is above occupied_thresh {occupied_thresh}: a pixel cannot be both free and occupied"),
        ));
    }
    let mode = match &doc["mode"] {
        Yaml::BadValue | Yaml::Null => RosMode::Trinary,
        Yaml::String(s) => RosMode::from_name(s.trim()).ok_or_else(|| {
            bad(
                "mode",
                format!("must be one of {:?}, got {s:?}", RosMode::NAMES),
            )
        })?,
        v => {
            return Err(bad(
                "mode",
                format!("must be one of {:?}, got {}", RosMode::NAMES, shown(v)),
            ))
        }
    };
    Ok(RosMapMeta {
        image,
        resolution,
        origin,
        negate,
        occupied_thresh,
        free_thresh,
        mode,
    })
}

/// The 1-based line where `key:` first starts a line, for naming it in an error.
fn line_of(text: &str, key: &str) -> Option<usize> {
    text.lines()
        .position(|l| {
            l.trim_start()
                .strip_prefix(key)
                .is_some_and(|rest| rest.trim_start().starts_with(':'))
        })
        .map(|i| i + 1)
}

fn number(v: &Yaml) -> Option<f64> {
    match v {
        Yaml::Real(_) => v.as_f64(),
        Yaml::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

/// A YAML value as an error message shows it.
fn shown(v: &Yaml) -> String {
    match v {
        Yaml::Real(s) => s.clone(),
        Yaml::Integer(i) => i.to_string(),
        Yaml::String(s) => format!("{s:?}"),
        Yaml::Boolean(b) => b.to_string(),
        Yaml::Array(_) => "a list of another shape".into(),
        Yaml::Hash(_) => "a mapping".into(),
        Yaml::Null => "nothing".into(),
        _ => "a value of another kind".into(),
    }
}

/// Reads a PGM image, binary (`P5`) or plain (`P2`): the header (magic, width, height,
/// maximum grey value, `#` comments between them), then the raster, one or (maximum over
/// 255) two big-endian bytes a pixel in `P5`, decimal numbers in `P2`. A cut raster, a
/// size out of range or a value over the maximum is refused, naming it.
///
/// ```rust
/// use jpiaco::formats::ros::parse_pgm;
///
/// let img = parse_pgm(b"P2\n# a 3x2 map\n3 2\n255\n0 254 205\n254 254 0\n").unwrap();
/// assert_eq!((img.width(), img.height()), (3, 2));
/// assert_eq!(img.pixels()[2], 205);
/// assert!(parse_pgm(b"P5\n3 2\n255\n\x00\xfe").unwrap_err().message.contains("cut short"));
/// ```
pub fn parse_pgm(bytes: &[u8]) -> Result<GreyImage, MapError> {
    let magic = bytes.get(..2);
    let plain = match magic {
        Some(b"P5") => false,
        Some(b"P2") => true,
        _ => {
            return Err(MapError::whole(
                "not a PGM image: it must start with P5 (binary) or P2 (plain)",
            ))
        }
    };
    let mut at = 2;
    let mut header = [0u32; 3];
    for (k, what) in ["width", "height", "maximum grey value"].iter().enumerate() {
        header[k] = next_number(bytes, &mut at).ok_or_else(|| {
            MapError::whole(format!(
                "the PGM header has no {what} (P5 or P2, width, height, maximum grey value)"
            ))
        })?;
    }
    let [width, height, maxval] = header;
    check_side("width", width)?;
    check_side("height", height)?;
    if !(1..=65535).contains(&maxval) {
        return Err(MapError::whole(format!(
            "the PGM's maximum grey value is {maxval}; it must be in 1..=65535"
        )));
    }
    let n = width as usize * height as usize;
    let pixels = if plain {
        let mut px = Vec::with_capacity(n);
        while px.len() < n {
            match next_number(bytes, &mut at) {
                Some(v) if v <= maxval => px.push(v as u16),
                Some(v) => {
                    return Err(MapError::whole(format!(
                        "pixel {} is {v}, over the maximum grey value {maxval}",
                        px.len() + 1
                    )))
                }
                None => return Err(cut(px.len(), n)),
            }
        }
        px
    } else {
        // One whitespace byte ends the header; the raster follows.
        if !bytes.get(at).is_some_and(u8::is_ascii_whitespace) {
            return Err(MapError::whole(
                "the PGM header must end with one whitespace byte after the maximum grey value",
            ));
        }
        at += 1;
        let size = if maxval > 255 { 2 } else { 1 };
        let raster = bytes.get(at..).unwrap_or_default();
        if raster.len() < n * size {
            return Err(cut(raster.len() / size, n));
        }
        raster[..n * size]
            .chunks_exact(size)
            .map(|c| {
                if size == 2 {
                    u16::from_be_bytes([c[0], c[1]])
                } else {
                    c[0] as u16
                }
            })
            .collect()
    };
    GreyImage::new(width, height, maxval as u16, pixels)
}

fn cut(got: usize, want: usize) -> MapError {
    MapError::whole(format!(
        "the PGM's raster is cut short: {got} of its {want} pixels"
    ))
}

/// The next decimal number of a PGM header or plain raster from `*at`, past whitespace and
/// `#` comments (to the end of their line); `None` at the end or on anything else.
fn next_number(bytes: &[u8], at: &mut usize) -> Option<u32> {
    loop {
        match bytes.get(*at)? {
            b'#' => {
                while bytes.get(*at).is_some_and(|&b| b != b'\n') {
                    *at += 1;
                }
            }
            b if b.is_ascii_whitespace() => *at += 1,
            _ => break,
        }
    }
    let start = *at;
    while bytes.get(*at).is_some_and(u8::is_ascii_digit) {
        *at += 1;
    }
    std::str::from_utf8(&bytes[start..*at]).ok()?.parse().ok()
}

/// Each pixel's meaning under `meta` (its mode, thresholds and negate), as nav2's `map_io`
/// decides it.
pub fn occupancy(meta: &RosMapMeta, image: &GreyImage) -> Vec<Occupancy> {
    let max = image.maxval as f64;
    image
        .pixels
        .iter()
        .map(|&p| {
            let shade = p as f64 / max;
            if meta.mode == RosMode::Raw {
                // The value itself, 0 to 255 on an 8-bit image.
                let value = (shade * 255.0).round() as u16;
                return match value {
                    v if v > RAW_LETHAL => Occupancy::Unknown,
                    v if v == RAW_LETHAL => Occupancy::Occupied,
                    _ => Occupancy::Free,
                };
            }
            let occ = if meta.negate { shade } else { 1.0 - shade };
            if occ > meta.occupied_thresh {
                Occupancy::Occupied
            } else if occ < meta.free_thresh || meta.mode == RosMode::Scale {
                // Scale mode: between the thresholds an occupancy of 1 to 99, free to nav2.
                Occupancy::Free
            } else {
                Occupancy::Unknown
            }
        })
        .collect()
}

/// The map of `meta` and its `image`: occupied cells blocked, unknown ones as `unknown` says.
///
/// ```rust
/// use jpiaco::formats::ros::{parse_pgm, parse_ros_yaml, ros_map, Unknown};
///
/// let meta = parse_ros_yaml(
///     "image: m.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n\
///      occupied_thresh: 0.65\nfree_thresh: 0.196\n",
/// )
/// .unwrap();
/// let img = parse_pgm(b"P2\n3 2\n255\n0 254 205\n254 254 254\n").unwrap();
/// let map = ros_map(meta, &img, Unknown::Blocked).unwrap();
/// assert!(!map.grid.free(0, 0) && map.grid.free(1, 0) && !map.grid.free(2, 0));
/// assert_eq!(map.unknown_cells, 1);
/// // The bottom-left cell's centre is a half cell off the origin.
/// assert_eq!(map.world(0, 1), [1.25, 2.25]);
/// ```
pub fn ros_map(meta: RosMapMeta, image: &GreyImage, unknown: Unknown) -> Result<RosMap, MapError> {
    let occ = occupancy(&meta, image);
    let unknown_cells = occ.iter().filter(|&&o| o == Occupancy::Unknown).count();
    let cells = occ
        .iter()
        .map(|&o| match (o, unknown) {
            (Occupancy::Occupied, _) | (Occupancy::Unknown, Unknown::Blocked) => 1,
            _ => 0,
        })
        .collect();
    let grid = Grid::from_cells(image.width, image.height, cells)
        .map_err(|e| MapError::whole(e.to_string()))?;
    Ok(RosMap {
        grid,
        meta,
        unknown_cells,
    })
}

/// The grid as a binary PGM (`P5`, 8 bits): free cells 254, walls 0, as `map_saver` writes them.
pub fn write_pgm(grid: &Grid) -> Vec<u8> {
    let (w, h) = (grid.width(), grid.height());
    let mut out = format!("P5\n# written by jpiaco\n{w} {h}\n255\n").into_bytes();
    for y in 0..h {
        for x in 0..w {
            out.push(if grid.free(x as i32, y as i32) {
                SAVED_FREE
            } else {
                SAVED_OCCUPIED
            });
        }
    }
    out
}

/// The YAML naming `image` with `resolution` and `origin`, in `map_saver`'s trinary form
/// and thresholds ([`SAVED_OCCUPIED_THRESH`], [`SAVED_FREE_THRESH`]).
pub fn write_ros_yaml(image: &str, resolution: f64, origin: [f64; 3]) -> String {
    let [x, y, yaw] = origin;
    format!(
        "image: {image}\nmode: trinary\nresolution: {resolution:?}\norigin: [{x:?}, {y:?}, {yaw:?}]\nnegate: 0\noccupied_thresh: {SAVED_OCCUPIED_THRESH:?}\nfree_thresh: {SAVED_FREE_THRESH:?}\n"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    const YAML: &str = "image: m.pgm\nresolution: 0.05\norigin: [-1.0, 2, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

    fn meta(extra: &str) -> RosMapMeta {
        parse_ros_yaml(&format!("{YAML}{extra}")).unwrap()
    }

    #[test]
    fn poses_are_cell_centres_in_metres_with_the_heading_out_of_each_cell() {
        let m = meta("");
        let g = Grid::new(3, 2).unwrap();
        // (0,1) the bottom-left cell, east to (1,1), north-east to (2,0).
        let path = [g.index(0, 1), g.index(1, 1), g.index(2, 0)];
        let p = m.placement().poses(&g, &path);
        let q = std::f64::consts::FRAC_PI_4;
        let close = |a: [f64; 3], b: [f64; 3]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12);
        assert!(close(p[0], [-0.975, 2.025, 0.0]), "{:?}", p[0]);
        assert!(close(p[1], [-0.925, 2.025, q]), "{:?}", p[1]);
        assert!(
            close(p[2], [-0.875, 2.075, q]),
            "the last keeps its heading: {:?}",
            p[2]
        );
        assert_eq!(m.placement().poses(&g, &path[..1])[0][2], 0.0);
    }

    #[test]
    fn trinary_as_map_server_reads_the_saver_colours() {
        let m = meta("");
        let img = GreyImage::new(4, 1, 255, vec![0, 254, 205, 255]).unwrap();
        use Occupancy::*;
        assert_eq!(occupancy(&m, &img), [Occupied, Free, Unknown, Free]);
        let neg = RosMapMeta { negate: true, ..m };
        assert_eq!(occupancy(&neg, &img), [Free, Occupied, Occupied, Occupied]);
    }

    #[test]
    fn scale_frees_between_the_thresholds_and_raw_reads_values() {
        use Occupancy::*;
        let img = GreyImage::new(5, 1, 255, vec![0, 128, 205, 254, 101]).unwrap();
        assert_eq!(
            occupancy(&meta("mode: scale\n"), &img),
            [Occupied, Free, Free, Free, Free]
        );
        let raw = GreyImage::new(5, 1, 255, vec![0, 99, 100, 101, 255]).unwrap();
        assert_eq!(
            occupancy(&meta("mode: raw\n"), &raw),
            [Free, Free, Occupied, Unknown, Unknown]
        );
    }

    #[test]
    fn sixteen_bit_and_plain_images_read_the_same() {
        let p2 = parse_pgm(b"P2 2 1 65535 0 65535").unwrap();
        let p5 = parse_pgm(b"P5\n2 1\n65535\n\x00\x00\xff\xff").unwrap();
        assert_eq!(p2, p5);
        assert_eq!(
            occupancy(&meta(""), &p5),
            [Occupancy::Occupied, Occupancy::Free]
        );
    }

    #[test]
    fn written_maps_read_back() {
        let g = crate::grid::generate::random_obstacles(7, 5, 0.3, 3).unwrap();
        let img = parse_pgm(&write_pgm(&g)).unwrap();
        let meta = parse_ros_yaml(&write_ros_yaml("x.pgm", 0.05, [-1.5, 0.25, 0.0])).unwrap();
        assert_eq!((meta.resolution, meta.origin), (0.05, [-1.5, 0.25, 0.0]));
        let back = ros_map(meta, &img, Unknown::Blocked).unwrap();
        assert_eq!(back.grid, g);
        assert_eq!(back.unknown_cells, 0);
    }

    #[test]
    fn bad_yaml_names_the_key_and_line() {
        let says = |text: &str, line: Option<usize>, what: &str| {
            let e = parse_ros_yaml(text).unwrap_err();
            assert_eq!(e.line, line, "{e}");
            assert!(e.message.contains(what), "{e} should say {what:?}");
        };
        says("image: [", Some(1), "not YAML");
        says("- a\n- b\n", None, "mapping of keys");
        says(&YAML.replace("negate: 0\n", ""), None, "no \"negate\"");
        says(
            &YAML.replace("0.05", "0"),
            Some(2),
            "resolution: must be a number",
        );
        says(
            &YAML.replace("[-1.0, 2, 0.0]", "[1, 2]"),
            Some(3),
            "origin: must be [x, y, yaw]",
        );
        says(
            &YAML.replace("negate: 0", "negate: 2"),
            Some(4),
            "negate: must be 0 or 1",
        );
        says(
            &YAML.replace("0.65", "1.5"),
            Some(5),
            "occupied_thresh: must be a number in [0, 1]",
        );
        says(
            &YAML.replace("0.196", "0.9"),
            Some(6),
            "above occupied_thresh",
        );
        says(
            &format!("{YAML}mode: fancy\n"),
            Some(7),
            "mode: must be one of",
        );
    }

    #[test]
    fn bad_images_are_refused_by_name() {
        let says = |bytes: &[u8], what: &str| {
            let e = parse_pgm(bytes).unwrap_err();
            assert!(e.message.contains(what), "{e} should say {what:?}");
        };
        says(b"P6\n1 1\n255\n\x00", "P5 (binary) or P2 (plain)");
        says(b"P5\n3", "no height");
        says(b"P5\n0 3\n255\n", "width is 0");
        says(b"P5\n5000 1\n255\n", "1..=4096");
        says(b"P5\n2 2\n0\n", "maximum grey value is 0");
        says(b"P2\n2 1\n100\n5 101\n", "pixel 2 is 101");
        says(b"P2\n2 2\n255\n1 2 3", "3 of its 4 pixels");
        assert!(GreyImage::new(2, 2, 255, vec![0; 3]).is_err());
    }
}

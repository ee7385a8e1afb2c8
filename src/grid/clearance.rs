//! A round robot on the grid: the free cells it cannot stand on, and the map it plans on.
//!
//! A free cell is *closed* to a robot of radius `r` (in cells) when the centre of some wall
//! cell lies within `r` of the cell's centre; the map's edge is not a wall. Every search and
//! colony plans on [`Clearance::open_grid`], the map with its closed cells blocked, so a path
//! keeps the robot's body off every wall; an optional safety margin ([`Inflation`], nav2's
//! inflation layer) raises the cost of the cells near a wall, so a path keeps off them where
//! it can. The distances come from an exact squared
//! Euclidean distance transform (Felzenszwalb and Huttenlocher's lower envelope of
//! parabolas, in integers): linear in the cells whatever the radius, where stamping a disk
//! around each wall grows with the radius squared. It is hand-written because the crates
//! that offer one are either unmaintained single-purpose crates or whole image libraries.

use super::{Grid, MAX_COST};
use crate::error::Error;

/// The largest radius accepted, in cells: the window an edit recomputes is `4r + 1` cells a
/// side, 513 at this bound.
pub const MAX_RADIUS_CELLS: f64 = 128.0;

/// The largest cost scaling accepted, per cell: past it the margin is all gone one cell out.
pub const MAX_COST_SCALING: f64 = 100.0;

/// Slack on the radius, in cells: a radius given in metres is divided by the resolution
/// (0.3 / 0.05 is 5.999999999999999 in floating point), and a wall exactly `r` away closes.
const RADIUS_SLACK: f64 = 1e-9;

/// "No wall in range": larger than any squared distance on a map of [`super::MAX_SIDE`] a side.
const FAR: u64 = u64::MAX / 4;

/// nav2's cost just outside the robot's inscribed radius (`INSCRIBED_INFLATED_OBSTACLE - 1`),
/// the top of its decay.
const NAV2_DECAY_TOP: f64 = 252.0;

/// A safety margin as nav2's inflation layer defines it, in cells: a free cell `d` cells
/// from the nearest wall centre, with `r < d <= radius` for a robot of radius `r`, gets
/// nav2's cost `252 * exp(-scaling * (d - r))` (rounded down, as nav2 does), mapped linearly
/// onto the terrain costs (252 is [`MAX_COST`], 0 is 1, rounded to the nearest); farther
/// cells keep their own. A cell's cost is then the larger of its painted terrain and this,
/// as nav2's master costmap takes the larger of its layers. So paths keep off walls where
/// they can.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inflation {
    /// `inflation_radius`, in cells (0: no margin).
    pub radius: f64,
    /// `cost_scaling_factor`, per cell (nav2's per metre times the resolution).
    pub scaling: f64,
}

impl Inflation {
    /// No margin.
    pub const NONE: Inflation = Inflation {
        radius: 0.0,
        scaling: 1.0,
    };

    /// The terrain cost of a free cell `d2` squared cells from the nearest wall centre, for
    /// a robot of `robot` cells (1 where the margin does not reach).
    pub fn cost(&self, robot: f64, d2: u64) -> u8 {
        if !within(d2, self.radius) {
            return 1;
        }
        let d = (d2 as f64).sqrt();
        let nav2 = (NAV2_DECAY_TOP * libm::exp(-self.scaling * (d - robot).max(0.0))).floor();
        1 + ((MAX_COST - 1) as f64 * nav2 / NAV2_DECAY_TOP).round() as u8
    }
}

/// Which free cells a robot of a given radius cannot stand on, and (with an [`Inflation`])
/// what the others cost near the walls, kept in step with edits.
#[derive(Clone, Debug, PartialEq)]
pub struct Clearance {
    radius: f64,
    inflation: Inflation,
    width: u32,
    /// 1 for a closed cell, 0 for any other (bytes, so a page can view them).
    closed: Vec<u8>,
    count: usize,
    /// Each cell's margin cost ([`Inflation::cost`]); empty without a margin.
    margin: Vec<u8>,
}

impl Clearance {
    /// The closed cells of `grid` for a robot of `radius` cells (0 closes none). A radius
    /// that is negative, not a number or over [`MAX_RADIUS_CELLS`] is refused.
    pub fn new(grid: &Grid, radius: f64) -> Result<Clearance, Error> {
        Clearance::with_margin(grid, radius, Inflation::NONE)
    }

    /// As [`Clearance::new`], with the safety margin `inflation` (its radius refused as the
    /// robot's is, its scaling by [`check_scaling`]).
    pub fn with_margin(grid: &Grid, radius: f64, inflation: Inflation) -> Result<Clearance, Error> {
        check_radius(radius)?;
        check_radius(inflation.radius)?;
        check_scaling(inflation.scaling)?;
        let (w, h) = (grid.width(), grid.height());
        let mut c = Clearance {
            radius,
            inflation,
            width: w,
            closed: vec![0; grid.len()],
            count: 0,
            margin: if inflation.radius > 0.0 {
                vec![1; grid.len()]
            } else {
                Vec::new()
            },
        };
        if radius > 0.0 || !c.margin.is_empty() {
            c.refresh(grid, [0, 0, w, h]);
        }
        Ok(c)
    }

    /// How far, in whole cells, a wall changes what this computes.
    fn reach(&self) -> u32 {
        self.radius.max(self.inflation.radius).floor() as u32
    }

    /// The margin cost of cell `i` (1 without a margin, on a wall and where it does not
    /// reach).
    #[inline]
    pub fn margin_cost(&self, i: u32) -> u8 {
        self.margin.get(i as usize).copied().unwrap_or(1)
    }

    /// The safety margin.
    pub fn inflation(&self) -> Inflation {
        self.inflation
    }

    /// The cost of free cell `i` on the open map: the larger of its painted terrain and its
    /// margin.
    #[inline]
    pub fn open_cost(&self, grid: &Grid, i: u32) -> u8 {
        grid.cost(i).max(self.margin_cost(i))
    }

    /// The radius, in cells.
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// Whether the free cell `i` is closed to the robot (false on a wall: a wall is not
    /// closed, it is a wall).
    #[inline]
    pub fn is_closed(&self, i: u32) -> bool {
        self.closed[i as usize] != 0
    }

    /// How many free cells are closed.
    pub fn count(&self) -> usize {
        self.count
    }

    /// One byte per cell, 1 where it is closed (a page draws them from a view of this).
    pub fn closed_bytes(&self) -> &[u8] {
        &self.closed
    }

    /// The closed cells' indices, in index order.
    pub fn closed_cells(&self) -> Vec<u32> {
        (0..self.closed.len() as u32)
            .filter(|&i| self.closed[i as usize] != 0)
            .collect()
    }

    /// `grid` with its closed cells blocked: the map the robot's centre moves on.
    pub fn open_grid(&self, grid: &Grid) -> Grid {
        if self.count == 0 && self.margin.is_empty() {
            return grid.clone();
        }
        // Built whole from its cells: blocking the closed cells one by one refreshes the
        // bit lines around each, several times the cost of the distance transform.
        let cells = grid
            .cells()
            .iter()
            .zip(&self.closed)
            .map(|(&c, &k)| c | k)
            .collect();
        let mut open =
            Grid::from_cells(grid.width(), grid.height(), cells).expect("the map's own size");
        if !grid.uniform() || !self.margin.is_empty() {
            for i in 0..grid.len() as u32 {
                let c = self.open_cost(grid, i);
                if c > 1 && open.free_index(i) {
                    let (x, y) = grid.coords(i);
                    open.set_cost(x, y, c).expect("a free cell takes its cost");
                }
            }
        }
        open
    }

    /// After the cell (x, y) of `grid` was blocked or freed: recomputes the cells it can
    /// close or open, or whose margin it changes (those within the radius or the margin's
    /// radius), and returns the ones that changed.
    pub fn update(&mut self, grid: &Grid, x: u32, y: u32) -> Vec<u32> {
        if self.radius == 0.0 && self.margin.is_empty() {
            // A wall painted on a closed cell is a wall now, not closed.
            let i = grid.index(x, y);
            if self.closed[i as usize] != 0 {
                self.closed[i as usize] = 0;
                self.count -= 1;
            }
            return Vec::new();
        }
        let reach = self.reach();
        let window = [
            x.saturating_sub(reach),
            y.saturating_sub(reach),
            (x + reach + 1).min(grid.width()),
            (y + reach + 1).min(grid.height()),
        ];
        let before: Vec<(u32, u8, u8)> = cells_in(window, self.width)
            .map(|i| (i, self.closed[i as usize], self.margin_cost(i)))
            .collect();
        self.refresh(grid, window);
        before
            .into_iter()
            .filter(|&(i, was, cost)| self.closed[i as usize] != was || self.margin_cost(i) != cost)
            .map(|(i, _, _)| i)
            .collect()
    }

    /// Refuses an endpoint the robot cannot stand on, naming it and the wall that closes it.
    pub fn check_endpoint(&self, grid: &Grid, what: &'static str, i: u32) -> Result<(), Error> {
        if !self.is_closed(i) {
            return Ok(());
        }
        let (x, y) = grid.coords(i);
        let (wx, wy) =
            nearest_wall(grid, x, y, self.radius).expect("a closed cell has a wall in range");
        let d = (((wx as f64 - x as f64).powi(2)) + ((wy as f64 - y as f64).powi(2))).sqrt();
        Err(Error::endpoint(
            what,
            format!(
                "{what} ({x},{y}) is free, but a robot of radius {:.2} cells cannot stand on it: \
                 the wall at ({wx},{wy}) is {d:.2} cells away",
                self.radius
            ),
        ))
    }

    /// Recomputes `closed` and `margin` over the cells of `window` (`[x0, y0, x1, y1)`),
    /// reading walls up to the larger radius beyond it.
    fn refresh(&mut self, grid: &Grid, window: [u32; 4]) {
        let reach = self.reach();
        let [x0, y0, x1, y1] = window;
        let read = [
            x0.saturating_sub(reach),
            y0.saturating_sub(reach),
            (x1 + reach).min(grid.width()),
            (y1 + reach).min(grid.height()),
        ];
        let d2 = wall_distance2(grid, read);
        let rw = (read[2] - read[0]) as usize;
        for y in y0..y1 {
            for x in x0..x1 {
                let i = grid.index(x, y);
                let k = (y - read[1]) as usize * rw + (x - read[0]) as usize;
                let free = grid.free_index(i);
                let now = (free && self.radius > 0.0 && within(d2[k], self.radius)) as u8;
                let was = std::mem::replace(&mut self.closed[i as usize], now);
                self.count = self.count + now as usize - was as usize;
                if let Some(m) = self.margin.get_mut(i as usize) {
                    *m = if free && now == 0 {
                        self.inflation.cost(self.radius, d2[k])
                    } else {
                        1
                    };
                }
            }
        }
    }
}

/// A robot's view of a painted map, kept in step with it cell by cell: its closed cells and
/// the map with them blocked and the margin on its costs ([`Clearance::open_grid`]), which
/// every search plans on. An editor keeps one so that painting a cell costs a window of
/// `4r + 1` cells a side (`r` the larger of the radius and the margin's), not a pass over the
/// map and a copy of it per search or frame.
#[derive(Clone, Debug)]
pub struct RobotMap {
    clearance: Clearance,
    open: Grid,
}

impl RobotMap {
    /// The robot of `radius` cells with the safety margin `inflation` on `grid` (refused
    /// as [`Clearance::with_margin`] refuses).
    pub fn new(grid: &Grid, radius: f64, inflation: Inflation) -> Result<RobotMap, Error> {
        let clearance = Clearance::with_margin(grid, radius, inflation)?;
        Ok(RobotMap {
            open: clearance.open_grid(grid),
            clearance,
        })
    }

    /// The closed cells.
    pub fn clearance(&self) -> &Clearance {
        &self.clearance
    }

    /// The map the robot's centre moves on.
    pub fn open(&self) -> &Grid {
        &self.open
    }

    /// After the cell (x, y) of `grid` was blocked or freed, or its cost changed: the closed
    /// cells around it, their margin and the open map follow. Returns the cells whose
    /// closedness or margin changed.
    pub fn update(&mut self, grid: &Grid, x: u32, y: u32) -> Vec<u32> {
        let changed = self.clearance.update(grid, x, y);
        for &i in changed.iter().chain([grid.index(x, y)].iter()) {
            let (cx, cy) = grid.coords(i);
            let free = grid.free_index(i) && !self.clearance.is_closed(i);
            self.open.set_blocked(cx, cy, !free);
            if free {
                self.open
                    .set_cost(cx, cy, self.clearance.open_cost(grid, i))
                    .expect("a free cell of the map takes its cost");
            }
        }
        changed
    }
}

/// Refuses a cost scaling that is not a number in `(0, MAX_COST_SCALING]`.
pub fn check_scaling(scaling: f64) -> Result<(), Error> {
    if scaling.is_finite() && scaling > 0.0 && scaling <= MAX_COST_SCALING {
        Ok(())
    } else {
        Err(Error::argument(
            "cost-scaling",
            format!("cost scaling {scaling} per cell is out of range: it must be in (0, {MAX_COST_SCALING}]"),
        ))
    }
}

/// Refuses a radius that is not a number in `0..=MAX_RADIUS_CELLS`.
pub fn check_radius(radius: f64) -> Result<(), Error> {
    if radius.is_finite() && (0.0..=MAX_RADIUS_CELLS).contains(&radius) {
        Ok(())
    } else {
        Err(Error::argument(
            "robot-radius",
            format!("robot radius {radius} cells is out of range: it must be in 0..={MAX_RADIUS_CELLS} cells"),
        ))
    }
}

/// Whether a squared distance `d2` (cells²) is within `radius` cells.
#[inline]
fn within(d2: u64, radius: f64) -> bool {
    d2 < FAR && (d2 as f64).sqrt() <= radius + RADIUS_SLACK
}

/// The cells of `window` (`[x0, y0, x1, y1)`) on a map `width` wide, row by row.
fn cells_in(window: [u32; 4], width: u32) -> impl Iterator<Item = u32> {
    let [x0, y0, x1, y1] = window;
    (y0..y1).flat_map(move |y| (x0..x1).map(move |x| y * width + x))
}

/// The nearest wall cell to (x, y) within `radius` cells, by a scan of the disk (for an
/// error message, not for planning).
fn nearest_wall(grid: &Grid, x: u32, y: u32, radius: f64) -> Option<(u32, u32)> {
    let reach = radius.floor() as i32;
    let mut best: Option<(i64, (u32, u32))> = None;
    for dy in -reach..=reach {
        for dx in -reach..=reach {
            let (cx, cy) = (x as i32 + dx, y as i32 + dy);
            let d2 = (dx * dx + dy * dy) as i64;
            if grid.in_bounds(cx, cy)
                && !grid.free(cx, cy)
                && within(d2 as u64, radius)
                && best.is_none_or(|(b, _)| d2 < b)
            {
                best = Some((d2, (cx as u32, cy as u32)));
            }
        }
    }
    best.map(|(_, c)| c)
}

/// The squared distance (cells²) from each cell of `window` (`[x0, y0, x1, y1)`, row by
/// row) to the centre of the nearest wall cell inside the window, or `FAR` when it has none:
/// the exact squared Euclidean distance transform, a pass down the columns and one along
/// the rows.
pub(crate) fn wall_distance2(grid: &Grid, window: [u32; 4]) -> Vec<u64> {
    let [x0, y0, x1, y1] = window;
    let (w, h) = ((x1 - x0) as usize, (y1 - y0) as usize);
    let mut d = vec![FAR; w * h];
    for y in 0..h {
        for x in 0..w {
            if !grid.free((x0 as usize + x) as i32, (y0 as usize + y) as i32) {
                d[y * w + x] = 0;
            }
        }
    }
    let mut env = Envelope::default();
    let mut line = Vec::with_capacity(w.max(h));
    for x in 0..w {
        line.clear();
        line.extend((0..h).map(|y| d[y * w + x]));
        env.transform(&mut line);
        for (y, &v) in line.iter().enumerate() {
            d[y * w + x] = v;
        }
    }
    for row in d.chunks_mut(w) {
        env.transform(row);
    }
    d
}

/// The lower envelope of the parabolas `f[v] + (q - v)^2` over one line, reused across lines.
#[derive(Default)]
struct Envelope {
    /// The parabolas' vertices, left to right.
    v: Vec<usize>,
    /// Where each parabola starts to be the lowest (the first starts at minus infinity).
    z: Vec<f64>,
}

impl Envelope {
    /// Replaces `f` by `q -> min over v of f[v] + (q - v)^2`; `FAR` entries take no part.
    fn transform(&mut self, f: &mut [u64]) {
        self.v.clear();
        self.z.clear();
        for q in 0..f.len() {
            if f[q] >= FAR {
                continue;
            }
            // Where parabola q meets the last one kept; pop those it hides entirely.
            let mut s = f64::NEG_INFINITY;
            while let Some(&p) = self.v.last() {
                let num = (f[q] + (q * q) as u64) as f64 - (f[p] + (p * p) as u64) as f64;
                s = num / (2 * (q - p)) as f64;
                if s <= *self.z.last().expect("z and v have the same length") {
                    self.v.pop();
                    self.z.pop();
                    s = f64::NEG_INFINITY;
                } else {
                    break;
                }
            }
            self.v.push(q);
            self.z.push(s);
        }
        if self.v.is_empty() {
            return;
        }
        let (v, z) = (&self.v, &self.z);
        let vals: Vec<u64> = v.iter().map(|&p| f[p]).collect();
        let mut k = 0;
        for (q, out) in f.iter_mut().enumerate() {
            while k + 1 < v.len() && z[k + 1] < q as f64 {
                k += 1;
            }
            let dq = q.abs_diff(v[k]) as u64;
            *out = vals[k] + dq * dq;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formats::map::parse_map;

    /// Closed by definition: a wall centre within `r` of the free cell's centre.
    fn brute(grid: &Grid, r: f64) -> Vec<u32> {
        (0..grid.len() as u32)
            .filter(|&i| {
                let (x, y) = grid.coords(i);
                grid.free_index(i)
                    && (0..grid.len() as u32).any(|j| {
                        let (wx, wy) = grid.coords(j);
                        let d2 = (wx as i64 - x as i64).pow(2) + (wy as i64 - y as i64).pow(2);
                        !grid.free_index(j) && (d2 as f64).sqrt() <= r + RADIUS_SLACK
                    })
            })
            .collect()
    }

    #[test]
    fn a_wall_closes_the_cells_within_the_radius_and_the_edge_closes_none() {
        let g = parse_map("00000\n00000\n00100\n00000\n00000\n").unwrap();
        assert_eq!(Clearance::new(&g, 0.0).unwrap().count(), 0);
        // Radius 1: the four straight neighbours; sqrt 2 adds the diagonals; 2 adds four more.
        assert_eq!(Clearance::new(&g, 1.0).unwrap().count(), 4);
        assert_eq!(Clearance::new(&g, 1.5).unwrap().count(), 8);
        assert_eq!(Clearance::new(&g, 2.0).unwrap().count(), 12);
        let empty = parse_map("000\n000\n").unwrap();
        assert_eq!(
            Clearance::new(&empty, 5.0).unwrap().count(),
            0,
            "the map's edge is no wall"
        );
    }

    #[test]
    fn the_transform_equals_the_definition_and_edits_keep_it() {
        let mut rng = crate::rng::Rng::new(7);
        for case in 0..60 {
            let (w, h) = (1 + rng.below(23), 1 + rng.below(17));
            let density = 0.1 + 0.02 * (case % 10) as f64;
            let mut g = crate::grid::generate::random_obstacles(w, h, density, case).unwrap();
            let r = [0.0, 0.5, 1.0, 1.5, 2.0, 2.3, 3.0, 4.7, 6.0][case as usize % 9];
            let mut c = Clearance::new(&g, r).unwrap();
            assert_eq!(
                c.closed_cells(),
                brute(&g, r),
                "case {case}, {w}x{h}, r {r}"
            );
            assert_eq!(c.count(), c.closed_cells().len());
            for _ in 0..8 {
                let (x, y) = (rng.below(w), rng.below(h));
                let before = c.closed.clone();
                g.set_blocked(x, y, g.free(x as i32, y as i32));
                let changed = c.update(&g, x, y);
                assert_eq!(
                    c.closed_cells(),
                    brute(&g, r),
                    "case {case} after ({x},{y})"
                );
                let diff: Vec<u32> = (0..g.len() as u32)
                    .filter(|&i| before[i as usize] != c.closed[i as usize])
                    .collect();
                let mut got = changed;
                got.sort_unstable();
                assert_eq!(got, diff, "update names exactly the cells that changed");
            }
        }
    }

    #[test]
    fn a_radius_out_of_range_is_refused_by_name() {
        let g = parse_map("00\n00\n").unwrap();
        for r in [-0.1, f64::NAN, f64::INFINITY, MAX_RADIUS_CELLS + 1.0] {
            let e = Clearance::new(&g, r).unwrap_err();
            assert_eq!(e.field(), Some("robot-radius"), "{r}");
            assert!(e.to_string().contains("0..=128"), "{e}");
        }
    }

    #[test]
    fn an_endpoint_the_robot_cannot_stand_on_is_refused_naming_the_wall() {
        let g = parse_map("0000\n0001\n0000\n").unwrap();
        let c = Clearance::new(&g, 1.0).unwrap();
        let e = c.check_endpoint(&g, "start", g.index(2, 1)).unwrap_err();
        assert_eq!(e.field(), Some("start"));
        assert!(e.to_string().contains("start (2,1) is free, but a robot of radius 1.00 cells cannot stand on it: the wall at (3,1) is 1.00 cells away"), "{e}");
        assert!(c.check_endpoint(&g, "goal", g.index(0, 0)).is_ok());
        let open = c.open_grid(&g);
        assert!(
            !open.free(2, 1) && !open.free(3, 0) && open.free(2, 0),
            "the map it plans on"
        );
    }
}

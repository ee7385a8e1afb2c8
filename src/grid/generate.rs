//! Generated maps for presets, tests and benchmarks, deterministic for a seed.

use crate::error::Error;
use crate::grid::{Grid, MAX_COST};
use crate::rng::Rng;

/// Each cell blocked with probability `density` (clamped to [0, 1]).
pub fn random_obstacles(width: u32, height: u32, density: f64, seed: u64) -> Result<Grid, Error> {
    let mut g = Grid::new(width, height)?;
    let density = density.clamp(0.0, 1.0);
    let mut rng = Rng::new(seed);
    for y in 0..height {
        for x in 0..width {
            if rng.next_f64() < density {
                g.set_blocked(x, y, true);
            }
        }
    }
    Ok(g)
}

/// A perfect maze (depth-first carving): corridors on even coordinates, one cell wide,
/// every free cell reachable from every other under every movement rule.
pub fn maze(width: u32, height: u32, seed: u64) -> Result<Grid, Error> {
    let mut g = Grid::new(width, height)?;
    for y in 0..height {
        for x in 0..width {
            g.set_blocked(x, y, true);
        }
    }
    let cw = width.div_ceil(2);
    let ch = height.div_ceil(2);
    let mut rng = Rng::new(seed);
    let mut seen = vec![false; (cw * ch) as usize];
    let mut stack = vec![(0u32, 0u32)];
    seen[0] = true;
    g.set_blocked(0, 0, false);
    while let Some(&(cx, cy)) = stack.last() {
        let mut next = [(0u32, 0u32); 4];
        let mut n = 0;
        for (dx, dy) in [(1i32, 0i32), (-1, 0), (0, 1), (0, -1)] {
            let nx = cx as i32 + dx;
            let ny = cy as i32 + dy;
            if nx >= 0
                && ny >= 0
                && (nx as u32) < cw
                && (ny as u32) < ch
                && !seen[(ny as u32 * cw + nx as u32) as usize]
            {
                next[n] = (nx as u32, ny as u32);
                n += 1;
            }
        }
        if n == 0 {
            stack.pop();
            continue;
        }
        let (nx, ny) = next[rng.below(n as u32) as usize];
        seen[(ny * cw + nx) as usize] = true;
        g.set_blocked(nx * 2, ny * 2, false);
        g.set_blocked(cx + nx, cy + ny, false); // the wall cell between, (2cx+2nx)/2
        stack.push((nx, ny));
    }
    Ok(g)
}

/// Room side of the rooms maps the page, `jpiaco gen rooms` and the quality suite make.
pub const ROOM_SIDE: u32 = 15;
/// Share of extra doors of those maps, so there is more than one way round a room.
pub const ROOM_EXTRA_DOORS: f64 = 0.3;

/// Rooms: a grid of square rooms of side `room` separated by one-cell walls, each wall
/// between neighbouring rooms pierced by one door at a random place, and a share of extra
/// doors (`extra_doors` in [0, 1]) so there is more than one way round.
pub fn rooms(
    width: u32,
    height: u32,
    room: u32,
    extra_doors: f64,
    seed: u64,
) -> Result<Grid, Error> {
    let mut g = Grid::new(width, height)?;
    let room = room.max(1);
    let pitch = room + 1;
    let mut rng = Rng::new(seed);
    for y in 0..height {
        for x in 0..width {
            if x % pitch == room || y % pitch == room {
                g.set_blocked(x, y, true);
            }
        }
    }
    let cols = width.div_ceil(pitch);
    let rows = height.div_ceil(pitch);
    // A spanning tree of doors (depth-first over rooms) keeps every room reachable.
    let mut seen = vec![false; (cols * rows) as usize];
    let mut stack = vec![(0u32, 0u32)];
    seen[0] = true;
    let door = |g: &mut Grid, rng: &mut Rng, a: (u32, u32), b: (u32, u32)| {
        // The door lies within the part of the wall the two rooms share: rooms cut short
        // by the map's edge share less than `room` cells (a full room draws among all
        // `room`).
        let (x, y) = if a.0 != b.0 {
            let span = room.min(g.height() - a.1 * pitch);
            (a.0.max(b.0) * pitch - 1, a.1 * pitch + rng.below(span))
        } else {
            let span = room.min(g.width() - a.0 * pitch);
            (a.0 * pitch + rng.below(span), a.1.max(b.1) * pitch - 1)
        };
        g.set_blocked(x, y, false);
    };
    while let Some(&(cx, cy)) = stack.last() {
        let mut next = Vec::with_capacity(4);
        for (dx, dy) in [(1i32, 0i32), (-1, 0), (0, 1), (0, -1)] {
            let (nx, ny) = (cx as i32 + dx, cy as i32 + dy);
            if nx >= 0
                && ny >= 0
                && (nx as u32) < cols
                && (ny as u32) < rows
                && !seen[(ny as u32 * cols + nx as u32) as usize]
            {
                next.push((nx as u32, ny as u32));
            }
        }
        if next.is_empty() {
            stack.pop();
            continue;
        }
        let n = next[rng.below(next.len() as u32) as usize];
        seen[(n.1 * cols + n.0) as usize] = true;
        door(&mut g, &mut rng, (cx, cy), n);
        stack.push(n);
    }
    for ry in 0..rows {
        for rx in 0..cols {
            for n in [(rx + 1, ry), (rx, ry + 1)] {
                if n.0 < cols && n.1 < rows && rng.next_f64() < extra_doors.clamp(0.0, 1.0) {
                    door(&mut g, &mut rng, (rx, ry), n);
                }
            }
        }
    }
    Ok(g)
}

/// Random axis-aligned rectangles of walls, each side 2..=max(3, map side / 10) cells
/// (width from the map's width, height from its height), placed until the share of wall
/// cells reaches `density` (clamped to [0, 1]). A rectangle may hang over the map's edge
/// (it is clipped), so every cell is equally likely to be covered, edges included.
pub fn blocks(width: u32, height: u32, density: f64, seed: u64) -> Result<Grid, Error> {
    let mut g = Grid::new(width, height)?;
    let density = density.clamp(0.0, 1.0);
    let cells = g.len() as u64;
    let target = density * cells as f64;
    let (max_w, max_h) = ((width / 10).max(3), (height / 10).max(3));
    let mut rng = Rng::new(seed);
    let mut blocked = 0u64;
    // Painted area, overlaps counted: once it is 32 times the map, less than e^-32 of the
    // map is expected uncovered, so stopping there only matters for density near 1.
    let mut painted = 0u64;
    while (blocked as f64) < target && painted < 32 * cells {
        let rw = 2 + rng.below(max_w - 1);
        let rh = 2 + rng.below(max_h - 1);
        painted += rw as u64 * rh as u64;
        for (x, y) in place_rectangle(&mut rng, width, height, rw, rh) {
            if g.free(x as i32, y as i32) {
                g.set_blocked(x, y, true);
                blocked += 1;
            }
        }
    }
    Ok(g)
}

/// A `rw` x `rh` rectangle at a random place, clipped to the `width` x `height` map: its
/// cells, row by row. The top-left corner is drawn in [-(rw-1), width-1] x [-(rh-1),
/// height-1], so a rectangle may hang over the edge and every cell is equally likely to be
/// covered, edges included ([`blocks`], [`mud`]).
fn place_rectangle(
    rng: &mut Rng,
    width: u32,
    height: u32,
    rw: u32,
    rh: u32,
) -> impl Iterator<Item = (u32, u32)> {
    let x0 = rng.below(width + rw - 1) as i64 - (rw as i64 - 1);
    let y0 = rng.below(height + rh - 1) as i64 - (rh as i64 - 1);
    let xs = x0.max(0) as u32..(x0 + rw as i64).min(width as i64) as u32;
    let ys = y0.max(0) as u32..(y0 + rh as i64).min(height as i64) as u32;
    ys.flat_map(move |y| xs.clone().map(move |x| (x, y)))
}

/// Share of wall cells scattered over the terrain maps ([`mud`], [`river`]).
pub const TERRAIN_WALLS: f64 = 0.1;
/// Share of a [`mud`] map's cells painted with mud (overlaps counted once).
pub const MUD_SHARE: f64 = 0.35;
/// The cost of a river cell of [`river`] (deep water: passable, but at the dearest cost).
pub const RIVER_COST: u8 = MAX_COST;
/// The cost of a ford across the river of [`river`].
pub const FORD_COST: u8 = 2;
/// The terrain's random streams are the walls' seed mixed with these ("mud", "river" in
/// ASCII), so the walls of a terrain map are the noise map's of the same seed.
const MUD_STREAM: u64 = 0x006d_7564;
const RIVER_STREAM: u64 = 0x0072_6976_6572;

/// Noise with mud: walls scattered with [`TERRAIN_WALLS`], then rectangles of mud (sides
/// 2..=max(3, side / 6), each of one cost drawn from 2..=9) until [`MUD_SHARE`] of the map
/// has a cost above 1. Where the cheapest path goes round a patch the shortest crosses,
/// the cost matters.
pub fn mud(width: u32, height: u32, seed: u64) -> Result<Grid, Error> {
    let mut g = random_obstacles(width, height, TERRAIN_WALLS, seed)?;
    let mut rng = Rng::new(seed ^ MUD_STREAM);
    let target = MUD_SHARE * g.len() as f64;
    let (max_w, max_h) = ((width / 6).max(3), (height / 6).max(3));
    let mut muddy = 0u64;
    let mut painted = 0u64;
    let cells = g.len() as u64;
    while (muddy as f64) < target && painted < 32 * cells {
        let rw = 2 + rng.below(max_w - 1);
        let rh = 2 + rng.below(max_h - 1);
        let cost = 2 + rng.below(MAX_COST as u32 - 1) as u8;
        painted += rw as u64 * rh as u64;
        for (x, y) in place_rectangle(&mut rng, width, height, rw, rh) {
            if g.free(x as i32, y as i32) {
                muddy += (g.cost(g.index(x, y)) == 1) as u64;
                g.set_cost(x, y, cost).expect("a free cell on the map");
            }
        }
    }
    Ok(g)
}

/// A river with fords: walls scattered with [`TERRAIN_WALLS`], and a river that meanders
/// from the left edge to the right across the middle (a sine of random phase, a sixth of
/// the height in amplitude), `max(2, height / 16)` cells wide, of cost [`RIVER_COST`].
/// `1 + width / 40` fords, each 2 or 3 cells wide, cross it at cost [`FORD_COST`]; the
/// river's cells are never walls, so the map stays joined. Start and goal at opposite
/// corners lie on opposite banks: a path swims or walks to a ford.
pub fn river(width: u32, height: u32, seed: u64) -> Result<Grid, Error> {
    let mut g = random_obstacles(width, height, TERRAIN_WALLS, seed)?;
    let mut rng = Rng::new(seed ^ RIVER_STREAM);
    let wide = (height / 16).max(2);
    let amplitude = height as f64 / 6.0;
    let phase = rng.next_f64() * std::f64::consts::TAU;
    let mut ford = vec![false; width as usize];
    for _ in 0..1 + width / 40 {
        let x0 = rng.below(width);
        for x in x0..(x0 + 2 + rng.below(2)).min(width) {
            ford[x as usize] = true;
        }
    }
    let mut last: Option<(u32, u32)> = None;
    for x in 0..width {
        let centre = height as f64 / 2.0
            + amplitude * (std::f64::consts::TAU * x as f64 / width as f64 + phase).sin();
        let top = (centre - wide as f64 / 2.0).round().max(0.0) as u32;
        let (mut from, mut to) = (top.min(height - 1), (top + wide).min(height));
        // Where the bend is steep, the column reaches its neighbour's rows, so no
        // diagonal step slips between two columns of water.
        if let Some((lf, lt)) = last {
            from = from.min(lt - 1);
            to = to.max(lf + 1);
        }
        last = Some((from, to));
        let cost = if ford[x as usize] {
            FORD_COST
        } else {
            RIVER_COST
        };
        for y in from..to {
            g.set_blocked(x, y, false);
            g.set_cost(x, y, cost).expect("a free cell on the map");
        }
    }
    Ok(g)
}

/// Start and goal of a generated map: the free cells nearest the top-left and bottom-right
/// corners (the corners themselves on a map with no free cell), joined by `carve_passage`.
/// Returns `(start, goal, walls unblocked)`. The suite, `jpiaco gen --connect` and the
/// page's presets all place their endpoints this way.
pub fn connect_corners(grid: &mut Grid) -> ((u32, u32), (u32, u32), u32) {
    let (w, h) = (grid.width(), grid.height());
    let s = grid.nearest_free(0, 0).unwrap_or((0, 0));
    let g = grid.nearest_free(w - 1, h - 1).unwrap_or((w - 1, h - 1));
    let carved = carve_passage(grid, s, g);
    (s, g, carved)
}

/// Makes `goal` reachable from `start` by unblocking the fewest walls, and returns how many
/// were unblocked (0 when they are already connected; then nothing changes).
///
/// A 0-1 breadth-first search over 4-connected moves, where entering a wall costs 1 and a
/// free cell 0, finds a route through the fewest walls; those walls are cleared. Only
/// orthogonal steps, so the passage is open under every movement rule (a `strict` path
/// exists exactly when a 4-connected one does, and `4` allows the fewest moves). Start or goal on a wall is cleared too.
/// Out-of-map endpoints change nothing and return 0.
pub fn carve_passage(grid: &mut Grid, start: (u32, u32), goal: (u32, u32)) -> u32 {
    let (w, h) = (grid.width(), grid.height());
    if start.0 >= w || start.1 >= h || goal.0 >= w || goal.1 >= h {
        return 0;
    }
    const UNSEEN: u8 = 0xff;
    const ROOT: u8 = 4;
    // Steps as (dx, dy); the parent of a cell is stored as the step that reached it.
    const STEPS: [(i32, i32); 4] = [(1, 0), (0, 1), (-1, 0), (0, -1)];
    let s = grid.index(start.0, start.1);
    let t = grid.index(goal.0, goal.1);
    let mut from = vec![UNSEEN; grid.len()];
    let mut queue = std::collections::VecDeque::new();
    from[s as usize] = ROOT;
    queue.push_back(s);
    // The cost is on the cell entered, so the first time a cell is reached (cells leave
    // the deque in order of cost) is by a cheapest route: each cell is queued once.
    'search: while let Some(c) = queue.pop_front() {
        let (x, y) = grid.coords(c);
        for (d, (dx, dy)) in STEPS.iter().enumerate() {
            let (nx, ny) = (x as i32 + dx, y as i32 + dy);
            if !grid.in_bounds(nx, ny) {
                continue;
            }
            let n = grid.index(nx as u32, ny as u32);
            if from[n as usize] != UNSEEN {
                continue;
            }
            from[n as usize] = d as u8;
            if grid.free_index(n) {
                queue.push_front(n);
            } else {
                queue.push_back(n);
            }
            if n == t {
                break 'search;
            }
        }
    }
    // Walk back from the goal (reached: the grid is connected under 4 moves when walls
    // count as passable) and clear every wall on the way.
    let mut carved = 0;
    let mut c = t;
    loop {
        let (x, y) = grid.coords(c);
        if !grid.free_index(c) {
            grid.set_blocked(x, y, false);
            carved += 1;
        }
        let d = from[c as usize];
        if d == ROOT {
            break;
        }
        let (dx, dy) = STEPS[d as usize];
        c = grid.index((x as i32 - dx) as u32, (y as i32 - dy) as u32);
    }
    carved
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Rule;
    use crate::search::astar::dijkstra;

    #[test]
    fn maze_is_connected() {
        for (w, h) in [(11, 11), (20, 15), (1, 7), (2, 2)] {
            let g = maze(w, h, 3).unwrap();
            let free: Vec<u32> = (0..g.len() as u32).filter(|&i| g.free_index(i)).collect();
            let last = *free.last().unwrap();
            assert!(dijkstra(&g, 0, last, Rule::Strict).found, "{w}x{h}");
        }
    }

    /// Whether every free cell is reachable from every other by 4-connected steps.
    fn one_component(g: &Grid) -> bool {
        let free: Vec<u32> = (0..g.len() as u32).filter(|&i| g.free_index(i)).collect();
        let Some(&first) = free.first() else {
            return true;
        };
        let mut seen = vec![false; g.len()];
        let mut stack = vec![first];
        seen[first as usize] = true;
        let mut reached = 0;
        while let Some(c) = stack.pop() {
            reached += 1;
            let (x, y) = g.coords(c);
            for (dx, dy) in [(1i32, 0i32), (-1, 0), (0, 1), (0, -1)] {
                let (nx, ny) = (x as i32 + dx, y as i32 + dy);
                if g.free(nx, ny) {
                    let n = g.index(nx as u32, ny as u32);
                    if !seen[n as usize] {
                        seen[n as usize] = true;
                        stack.push(n);
                    }
                }
            }
        }
        reached == free.len()
    }

    #[test]
    fn rooms_are_connected() {
        // Sizes that are not a multiple of the pitch leave rooms cut short at the edges;
        // those get their doors too.
        let sizes = [
            (64, 64, 7),
            (50, 33, 5),
            (10, 10, 20),
            (100, 100, 15),
            (40, 37, 15),
            (17, 90, 15),
        ];
        for (w, h, room) in sizes {
            for seed in 0..20 {
                let g = rooms(w, h, room, 0.25, seed).unwrap();
                assert!(one_component(&g), "{w}x{h}, room {room}, seed {seed}");
            }
        }
    }

    /// Whether `goal` is reachable from `start` under `rule` (Dijkstra, the reference).
    fn joined(g: &Grid, s: (u32, u32), t: (u32, u32), rule: Rule) -> bool {
        dijkstra(g, g.index(s.0, s.1), g.index(t.0, t.1), rule).found
    }

    /// The endpoints a preset gets: the free cells nearest the two corners.
    fn corners(g: &Grid) -> ((u32, u32), (u32, u32)) {
        let (w, h) = (g.width(), g.height());
        (
            g.nearest_free(0, 0).unwrap_or((0, 0)),
            g.nearest_free(w - 1, h - 1).unwrap_or((w - 1, h - 1)),
        )
    }

    #[test]
    fn a_full_wall_is_pierced_with_the_fewest_cells() {
        // A wall of thickness 3 from edge to edge: 3 cells is the least that joins S and G.
        let mut g = Grid::new(12, 9).unwrap();
        for y in 0..9 {
            for x in 5..8 {
                g.set_blocked(x, y, true);
            }
        }
        for rule in [Rule::Strict, Rule::Cut] {
            assert!(!joined(&g, (0, 0), (11, 8), rule));
        }
        let before = g.clone();
        assert_eq!(carve_passage(&mut g, (0, 0), (11, 8)), 3);
        for rule in [Rule::Strict, Rule::Cut] {
            assert!(joined(&g, (0, 0), (11, 8), rule), "{rule:?}");
        }
        // Only walls were touched, and exactly three of them, in one row.
        let opened: Vec<(u32, u32)> = (0..g.len() as u32)
            .filter(|&i| g.cells()[i as usize] != before.cells()[i as usize])
            .map(|i| g.coords(i))
            .collect();
        assert_eq!(opened.len(), 3);
        assert!(opened
            .iter()
            .all(|&(x, y)| (5..8).contains(&x) && y == opened[0].1));
        // A staircase wall from (0,9) to (9,0), closed under the cut rule too: every
        // 4-connected route crosses two of its cells (x + y = 9 and x + y = 10).
        let mut d = Grid::new(10, 10).unwrap();
        for i in 0..10 {
            d.set_blocked(i, 9 - i, true);
            if i > 0 {
                d.set_blocked(i, 10 - i, true);
            }
        }
        assert!(!joined(&d, (0, 0), (9, 9), Rule::Cut));
        assert_eq!(carve_passage(&mut d, (0, 0), (9, 9)), 2);
        assert!(joined(&d, (0, 0), (9, 9), Rule::Strict));
    }

    #[test]
    fn a_connected_map_is_left_alone() {
        let mut g = random_obstacles(60, 40, 0.2, 11).unwrap();
        let (s, t) = corners(&g);
        assert!(joined(&g, s, t, Rule::Strict));
        let before = g.clone();
        assert_eq!(carve_passage(&mut g, s, t), 0);
        assert_eq!(g, before);
        // Start equal to goal, free: nothing to do; on a wall: that one cell.
        assert_eq!(carve_passage(&mut g, s, s), 0);
        let mut one = Grid::new(1, 1).unwrap();
        one.set_blocked(0, 0, true);
        assert_eq!(carve_passage(&mut one, (0, 0), (0, 0)), 1);
        assert!(one.free(0, 0));
        // Off the map: nothing.
        assert_eq!(carve_passage(&mut g, (60, 0), t), 0);
        assert_eq!(g, before);
    }

    #[test]
    fn carving_matches_the_fewest_walls_by_brute_force() {
        // On small random maps, compare with a plain Dijkstra over 4 moves where entering
        // a wall costs 1.
        for seed in 0..200u64 {
            let (w, h) = (3 + (seed % 7) as u32, 3 + (seed % 5) as u32);
            let g = random_obstacles(w, h, 0.55, seed).unwrap();
            let (s, t) = ((0, 0), (w - 1, h - 1));
            let n = g.len();
            let mut dist = vec![u32::MAX; n];
            let si = g.index(s.0, s.1) as usize;
            dist[si] = g.cells()[si] as u32;
            let mut done = vec![false; n];
            for _ in 0..n {
                let c = (0..n)
                    .filter(|&i| !done[i])
                    .min_by_key(|&i| dist[i])
                    .unwrap();
                done[c] = true;
                let (x, y) = g.coords(c as u32);
                for (dx, dy) in [(1i32, 0i32), (-1, 0), (0, 1), (0, -1)] {
                    let (nx, ny) = (x as i32 + dx, y as i32 + dy);
                    if g.in_bounds(nx, ny) {
                        let m = g.index(nx as u32, ny as u32) as usize;
                        let d = dist[c] + g.cells()[m] as u32;
                        dist[m] = dist[m].min(d);
                    }
                }
            }
            let want = dist[g.index(t.0, t.1) as usize];
            let mut carved = g.clone();
            assert_eq!(carve_passage(&mut carved, s, t), want, "seed {seed}");
            assert!(joined(&carved, s, t, Rule::Strict), "seed {seed}");
        }
    }

    #[test]
    fn generated_maps_are_connected_after_carving() {
        let mut searcher = crate::search::Searcher::new();
        let mut carved_some = 0;
        for seed in 0..40u64 {
            let density = [0.1, 0.25, 0.35, 0.45][seed as usize % 4];
            let maps = [
                random_obstacles(100, 100, density, seed).unwrap(),
                blocks(100, 100, density, seed).unwrap(),
                rooms(100, 100, 15, 0.25, seed).unwrap(),
            ];
            for mut g in maps {
                let (s, t) = corners(&g);
                let n = carve_passage(&mut g, s, t);
                carved_some += (n > 0) as u32;
                let (si, ti) = (g.index(s.0, s.1), g.index(t.0, t.1));
                for rule in Rule::ALL {
                    assert!(
                        searcher.jps(&g, si, ti, rule).found,
                        "seed {seed}, density {density}, {rule:?}"
                    );
                    assert!(joined(&g, s, t, rule), "seed {seed}, {rule:?}");
                }
                // Carving again finds nothing to do.
                assert_eq!(carve_passage(&mut g, s, t), 0);
            }
        }
        // At these densities some maps really were cut off before.
        assert!(carved_some > 5, "{carved_some}");
    }

    #[test]
    fn blocks_reach_the_density_and_are_deterministic() {
        for (w, h, d) in [(100, 100, 0.25), (64, 30, 0.45), (10, 10, 0.3), (1, 1, 0.5)] {
            let g = blocks(w, h, d, 3).unwrap();
            let share = g.cells().iter().filter(|&&c| c == 1).count() as f64 / g.len() as f64;
            // At least the density, overshooting by at most one rectangle.
            let max_area = ((w / 10).max(3) * (h / 10).max(3)) as f64 / g.len() as f64;
            assert!(share >= d && share <= d + max_area, "{w}x{h}: {share}");
            assert_eq!(g, blocks(w, h, d, 3).unwrap());
            if w > 1 {
                assert_ne!(g, blocks(w, h, d, 4).unwrap());
            }
        }
        assert!(blocks(30, 30, 1.0, 1)
            .unwrap()
            .cells()
            .iter()
            .all(|&c| c == 1));
        assert!(blocks(30, 30, 0.0, 1)
            .unwrap()
            .cells()
            .iter()
            .all(|&c| c == 0));
        // Rectangles, not noise: most walls have a wall neighbour on each axis.
        let g = blocks(100, 100, 0.25, 8).unwrap();
        let walls: Vec<(u32, u32)> = (0..g.len() as u32)
            .filter(|&i| !g.free_index(i))
            .map(|i| g.coords(i))
            .collect();
        let paired = walls
            .iter()
            .filter(|&&(x, y)| {
                let (x, y) = (x as i32, y as i32);
                // Off the map counts as wall: a rectangle may be clipped to one cell wide.
                let wall = |x, y| !g.in_bounds(x, y) || !g.free(x, y);
                (wall(x - 1, y) || wall(x + 1, y)) && (wall(x, y - 1) || wall(x, y + 1))
            })
            .count();
        assert_eq!(paired, walls.len(), "every wall cell lies in a 2x2 block");
    }

    #[test]
    fn mud_covers_its_share_with_every_cost() {
        for (side, seed) in [(20, 1), (100, 2026), (256, 7)] {
            let g = mud(side, side, seed).unwrap();
            assert_eq!(g, mud(side, side, seed).unwrap());
            let costs = g.costs().expect("a mud map has costs");
            let muddy = costs.iter().filter(|&&c| c > 1).count() as f64 / g.len() as f64;
            // At least the share, overshooting by at most one patch.
            let patch = ((side / 6).max(3).pow(2)) as f64 / g.len() as f64;
            assert!(
                muddy >= MUD_SHARE * (1.0 - TERRAIN_WALLS) - patch,
                "{side}: {muddy}"
            );
            assert!(muddy <= MUD_SHARE + patch, "{side}: {muddy}");
            if side >= 100 {
                for c in 2..=MAX_COST {
                    assert!(costs.contains(&c), "{side}: no mud of cost {c}");
                }
            }
        }
    }

    #[test]
    fn the_river_parts_the_corners_and_its_fords_cross_it() {
        for (side, seed) in [(20, 1), (50, 2026), (100, 3), (256, 2026), (60, 9)] {
            let mut g = river(side, side, seed).unwrap();
            let (s, t, _) = connect_corners(&mut g);
            let costs = g.costs().unwrap().to_vec();
            assert!(costs.contains(&RIVER_COST) && costs.contains(&FORD_COST));
            // With every river cell a wall, the banks are apart under every rule: no
            // diagonal slips between two columns of water.
            let mut dry = g.clone();
            for i in 0..g.len() as u32 {
                if costs[i as usize] > 1 {
                    let (x, y) = g.coords(i);
                    dry.set_blocked(x, y, true);
                }
            }
            for rule in Rule::ALL {
                assert!(joined(&g, s, t, rule), "{side} {rule:?}");
                assert!(
                    !joined(&dry, s, t, rule),
                    "{side} {rule:?}: the river leaks"
                );
            }
        }
    }

    #[test]
    fn density_is_respected() {
        let g = random_obstacles(100, 100, 0.3, 9).unwrap();
        let blocked = g.cells().iter().filter(|&&c| c == 1).count();
        assert!((2700..3300).contains(&blocked), "{blocked}");
        assert_eq!(g, random_obstacles(100, 100, 0.3, 9).unwrap());
    }
}

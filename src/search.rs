//! What the exact searches (JPS, A*, Dijkstra) share: their result, the open list and
//! per-cell state that is reused across queries, so one query costs its work, not the map size.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::grid::Grid;
use crate::metrics::{path_metrics, turning_points, PathMetrics};

/// The answer of one exact search.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SearchResult {
    /// Whether the goal is reachable from the start; when it is not, `path` is empty and
    /// `length` is 0.
    pub found: bool,
    /// Length of `path` (0 when not found).
    pub length: f64,
    /// Every cell from start to goal.
    pub path: Vec<u32>,
    /// Start, the cells where the path turns, and goal.
    pub jump_points: Vec<u32>,
    /// Every node the search put on its open list (for JPS: every jump point it generated).
    pub generated: Vec<u32>,
    /// Nodes taken off the open list and expanded.
    pub expanded: u32,
    /// Length, turns and turn angles of `path`, for comparing it with a colony's path.
    pub metrics: PathMetrics,
}

impl SearchResult {
    /// The result for `path` (empty when not found) with its metrics and turning points.
    pub fn finish(grid: &Grid, path: Vec<u32>, generated: Vec<u32>, expanded: u32) -> Self {
        let found = !path.is_empty();
        let metrics = path_metrics(grid, &path);
        SearchResult {
            found,
            length: metrics.length,
            jump_points: turning_points(grid, &path),
            path,
            generated,
            expanded,
            metrics,
        }
    }
}

/// An open-list entry. Costs are non-negative, so their IEEE bits order like the numbers:
/// the heap compares integers, not floats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct OpenNode {
    f: u64,
    g: u64,
    pub idx: u32,
}

impl OpenNode {
    #[inline]
    pub fn new(f: f64, g: f64, idx: u32) -> Self {
        OpenNode {
            f: f.to_bits(),
            g: g.to_bits(),
            idx,
        }
    }

    #[inline]
    pub fn g(&self) -> f64 {
        f64::from_bits(self.g)
    }
}

impl PartialOrd for OpenNode {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for OpenNode {
    /// Max-heap order: smallest f first, then the deeper node (largest g), then the
    /// lower index, so ties break the same way on every platform.
    #[inline]
    fn cmp(&self, o: &Self) -> Ordering {
        o.f.cmp(&self.f)
            .then(self.g.cmp(&o.g))
            .then(o.idx.cmp(&self.idx))
    }
}

/// Reusable per-cell search state. A generation stamp marks which entries belong to
/// the current query, so nothing is cleared between queries.
#[derive(Default)]
pub struct Searcher {
    stamp: Vec<u32>,
    closed: Vec<u32>,
    pub(crate) g: Vec<f64>,
    pub(crate) parent: Vec<u32>,
    generation: u32,
    pub(crate) open: BinaryHeap<OpenNode>,
    pub(crate) generated: Vec<u32>,
}

impl Searcher {
    /// An empty searcher; its buffers are sized to the map on the first query (and again
    /// only when the map's size changes).
    pub fn new() -> Self {
        Self::default()
    }

    /// Starts a query on a map of `n` cells.
    pub(crate) fn begin(&mut self, n: usize) {
        if self.stamp.len() != n {
            self.stamp = vec![0; n];
            self.closed = vec![0; n];
            self.g = vec![0.0; n];
            self.parent = vec![0; n];
            self.generation = 0;
        }
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            self.stamp.fill(0);
            self.closed.fill(0);
            self.generation = 1;
        }
        self.open.clear();
        self.generated = Vec::new();
    }

    #[inline]
    pub(crate) fn is_closed(&self, i: u32) -> bool {
        self.closed[i as usize] == self.generation
    }

    #[inline]
    pub(crate) fn close(&mut self, i: u32) {
        self.closed[i as usize] = self.generation;
    }

    /// Offers node `i` with cost `g` from `parent`; pushes it if it is new or better.
    #[inline]
    pub(crate) fn relax(&mut self, i: u32, g: f64, h: f64, parent: u32) {
        let iu = i as usize;
        if self.stamp[iu] == self.generation {
            if g >= self.g[iu] || self.closed[iu] == self.generation {
                return;
            }
        } else {
            self.stamp[iu] = self.generation;
            self.generated.push(i);
        }
        self.g[iu] = g;
        self.parent[iu] = parent;
        self.open.push(OpenNode::new(g + h, g, i));
    }

    /// The chain of parents from `goal` back to `start`, in start-to-goal order.
    pub(crate) fn chain(&self, start: u32, goal: u32) -> Vec<u32> {
        let mut out = vec![goal];
        let mut c = goal;
        while c != start {
            c = self.parent[c as usize];
            out.push(c);
        }
        out.reverse();
        out
    }
}

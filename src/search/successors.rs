//! JPS's pruned successor directions, by incoming direction and neighbourhood, one table a rule.

use std::sync::OnceLock;

use crate::grid::{nb_free, Neighbourhood, Rule, DX, DY, NEIGHBOURHOODS};
use crate::search::NO_DIR;

/// Incoming directions a successor table is indexed by: the eight moves and [`NO_DIR`].
const FROM_DIRS: usize = NO_DIR as usize + 1;

/// Pruned successor directions (a bit mask over direction indices) by incoming direction
/// and neighbourhood, for one rule. Directions whose first step is illegal are left out,
/// so a jump never starts into a wall.
pub(crate) type SuccessorTable = [[u8; NEIGHBOURHOODS]; FROM_DIRS];

/// The successor table of `rule`, built on first use.
pub(crate) fn successor_table(rule: Rule) -> &'static SuccessorTable {
    static TABLES: OnceLock<[Box<SuccessorTable>; 2]> = OnceLock::new();
    let t = TABLES.get_or_init(|| [build_successors(Rule::Strict), build_successors(Rule::Cut)]);
    &t[(rule == Rule::Cut) as usize]
}

fn build_successors(rule: Rule) -> Box<SuccessorTable> {
    let mut t = Box::new([[0u8; NEIGHBOURHOODS]; FROM_DIRS]);
    for (from, row) in t.iter_mut().enumerate() {
        for (nb, cell) in row.iter_mut().enumerate() {
            let (dx, dy) = if from == NO_DIR as usize {
                (0, 0)
            } else {
                (DX[from], DY[from])
            };
            *cell = pruned(nb, dx, dy, rule == Rule::Strict) & crate::grid::nb_moves(nb, rule);
        }
    }
    t
}

/// The directions worth scanning from a cell with neighbourhood `nb`, reached by a move
/// (dx, dy); all eight at the start (0, 0).
fn pruned(nb: Neighbourhood, dx: i32, dy: i32, strict: bool) -> u8 {
    let free = |x: i32, y: i32| nb_free(nb, x, y);
    let bit = |x: i32, y: i32| 1u8 << crate::grid::dir_of(x, y).expect("a unit move");
    if dx == 0 && dy == 0 {
        return u8::MAX;
    }
    if dx != 0 && dy != 0 {
        let mut m = bit(dx, 0) | bit(0, dy) | bit(dx, dy);
        if !strict {
            if !free(-dx, 0) {
                m |= bit(-dx, dy);
            }
            if !free(0, -dy) {
                m |= bit(dx, -dy);
            }
        }
        return m;
    }
    let mut m = bit(dx, dy);
    let (sx, sy) = (dy, dx);
    for s in [1, -1] {
        let (px, py) = (sx * s, sy * s);
        if strict {
            if free(px, py) && !free(px - dx, py - dy) {
                m |= bit(px, py) | bit(px + dx, py + dy);
            }
        } else if !free(px, py) {
            m |= bit(px + dx, py + dy);
        }
    }
    m
}

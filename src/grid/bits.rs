//! The map as bits: bit lines with a blocked border, their jump stop tables, 3x3 neighbourhoods.

/// One stop table per diagonal rule and scan direction (towards higher or lower bits).
pub(super) const STOP_SLOTS: usize = 4;

/// The `goal` of a [`BitLines::scan`] with no goal on its line.
pub(super) const NO_GOAL: usize = usize::MAX;

/// Bits per word of a bit line.
const WORD_BITS: usize = 64;

/// The stop table of a scan under `strict` (or `cut`) towards higher bits (`forward`).
#[inline]
pub(super) fn stop_slot(strict: bool, forward: bool) -> usize {
    (strict as usize) << 1 | forward as usize
}

/// The 3x3 neighbourhood of a cell, 1 = blocked (outside the map counts as blocked): the
/// cell at offset (dx, dy) is bit `3 * (dy + 1) + (dx + 1)`. The searches look up their
/// moves and pruned successors by this pattern in tables of [`NEIGHBOURHOODS`] entries.
pub(crate) type Neighbourhood = usize;

/// Number of distinct [`Neighbourhood`] patterns.
pub(crate) const NEIGHBOURHOODS: usize = 1 << 9;

/// Cells on a side of a neighbourhood.
const NEIGHBOURHOOD_SIDE: usize = 3;

/// The free neighbours (of eight) of a cell with neighbourhood `nb`.
#[inline(always)]
pub(crate) fn nb_free_count(nb: Neighbourhood) -> u32 {
    const CENTRE: Neighbourhood = 1 << 4;
    // Nine bits with the centre's set: the blocked neighbours and the centre.
    9 - (nb | CENTRE).count_ones()
}

/// Whether a cell with neighbourhood `nb` has at most four free neighbours, as every cell
/// of a maze of corridors one cell wide has at most but the odd junction (and so do the
/// corners of rooms, or cells among dense walls).
#[inline(always)]
pub(crate) fn nb_narrow(nb: Neighbourhood) -> bool {
    nb_free_count(nb) <= 4
}

/// Whether the neighbour at offset (dx, dy) is free in pattern `nb`.
#[inline]
pub(crate) fn nb_free(nb: Neighbourhood, dx: i32, dy: i32) -> bool {
    nb >> (NEIGHBOURHOOD_SIDE as i32 * (dy + 1) + dx + 1) & 1 == 0
}

/// Lines of bits (1 = blocked) with a blocked border: line `l` holds cells `-1..=n` of one
/// row (or column) of the map at bits `0..=n+1`; lines `0` and `count-1` are the border.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct BitLines {
    words: usize,
    data: Vec<u64>,
}

impl BitLines {
    pub(super) fn new(lines: usize, bits: usize) -> BitLines {
        let mut b = BitLines::zeros(lines, bits);
        for l in 0..lines {
            for i in 0..b.words * WORD_BITS {
                let border = l == 0 || l == lines - 1 || i == 0 || i >= bits - 1;
                if border {
                    b.set(l, i, true);
                }
            }
        }
        b
    }

    fn zeros(lines: usize, bits: usize) -> BitLines {
        let words = bits.div_ceil(WORD_BITS);
        BitLines {
            words,
            data: vec![0; lines * words],
        }
    }

    fn lines(&self) -> usize {
        self.data.len() / self.words
    }

    #[inline]
    pub(super) fn set(&mut self, line: usize, bit: usize, v: bool) {
        let w = &mut self.data[line * self.words + bit / WORD_BITS];
        if v {
            *w |= 1 << (bit % WORD_BITS);
        } else {
            *w &= !(1 << (bit % WORD_BITS));
        }
    }

    #[inline]
    fn word(&self, line: usize, k: usize) -> u64 {
        self.data[line * self.words + k]
    }

    /// Whether bit `b` of line `l` is set (the cell is blocked).
    #[inline]
    pub fn get(&self, l: usize, b: usize) -> bool {
        self.word(l, b / WORD_BITS) >> (b % WORD_BITS) & 1 == 1
    }

    /// Bits `b..b + 3` of line `l` as the low three bits.
    #[inline]
    fn bits3(&self, l: usize, b: usize) -> usize {
        let (k, o) = (b / WORD_BITS, b % WORD_BITS);
        let mut v = self.word(l, k) >> o;
        if o + 3 > WORD_BITS {
            v |= self.word(l, k + 1) << (WORD_BITS - o);
        }
        (v & 0b111) as usize
    }

    /// Bits `b..b + 3` of lines `l`, `l + 1` and `l + 2`, three bits a line from the low
    /// end: one slice bounds test for the three word reads.
    #[inline(always)]
    pub(super) fn bits3x3(&self, l: usize, b: usize) -> usize {
        let (k, o) = (b / WORD_BITS, b % WORD_BITS);
        if o + NEIGHBOURHOOD_SIDE > WORD_BITS {
            return self.bits3x3_straddling(l, b);
        }
        let n = self.words;
        let i = l * n + k;
        let d = &self.data[i..=i + 2 * n];
        let mask = (1 << NEIGHBOURHOOD_SIDE) - 1;
        let line = |w: u64| ((w >> o) & mask) as usize;
        line(d[0]) | line(d[n]) << NEIGHBOURHOOD_SIDE | line(d[2 * n]) << (2 * NEIGHBOURHOOD_SIDE)
    }

    /// [`BitLines::bits3x3`] where the three bits straddle two words (one column in 64).
    #[cold]
    fn bits3x3_straddling(&self, l: usize, b: usize) -> usize {
        self.bits3(l, b)
            | self.bits3(l + 1, b) << NEIGHBOURHOOD_SIDE
            | self.bits3(l + 2, b) << (2 * NEIGHBOURHOOD_SIDE)
    }

    /// Word `k` of the stops of line `l` for a scan towards higher bits (`forward`) or
    /// lower ones: the cells that are blocked or, entered by that scan, have a forced
    /// neighbour in the side lines `l - 1` and `l + 1` under the rule.
    fn stop_word(&self, l: usize, k: usize, forward: bool, strict: bool) -> u64 {
        let n = self.words;
        // The side line shifted by one: bit i holds the side cell one step behind (forward)
        // or ahead of cell i.
        let shifted = |line: usize, towards_high: bool| -> u64 {
            let w = self.word(line, k);
            if towards_high {
                let carry = if k > 0 {
                    self.word(line, k - 1) >> (WORD_BITS - 1)
                } else {
                    1
                };
                (w << 1) | carry
            } else {
                let carry = if k + 1 < n {
                    self.word(line, k + 1) << (WORD_BITS - 1)
                } else {
                    1 << (WORD_BITS - 1)
                };
                (w >> 1) | carry
            }
        };
        let wall = self.word(l, k);
        let mut forced = 0;
        for side in [l - 1, l + 1] {
            let s = self.word(side, k);
            forced |= if strict {
                // Side cell free, the one behind it (against the move) blocked.
                !s & shifted(side, forward)
            } else {
                // Side cell blocked, the one ahead of it free.
                s & !shifted(side, !forward)
            };
        }
        wall | forced
    }

    /// Scans `stops` (a stop table of these lines) on line `l` from bit `b` (exclusive)
    /// towards higher bits (`FORWARD`) or lower ones, for the first stop or `goal`
    /// ([`NO_GOAL`] for none). Returns its bit and whether it is blocked.
    #[inline(always)]
    pub fn scan<const FORWARD: bool>(
        &self,
        stops: &BitLines,
        l: usize,
        b: usize,
        goal: usize,
    ) -> (usize, bool) {
        let base = l * self.words;
        let pos = if FORWARD {
            let mut k = (b + 1) / WORD_BITS;
            let mut hit = stops.data[base + k] & (!0u64 << ((b + 1) % WORD_BITS));
            while hit == 0 {
                k += 1;
                hit = stops.data[base + k];
            }
            k * WORD_BITS + hit.trailing_zeros() as usize
        } else {
            let mut k = (b - 1) / WORD_BITS;
            let mut hit = stops.data[base + k] & (!0u64 >> (WORD_BITS - 1 - (b - 1) % WORD_BITS));
            while hit == 0 {
                k -= 1;
                hit = stops.data[base + k];
            }
            k * WORD_BITS + WORD_BITS - 1 - hit.leading_zeros() as usize
        };
        // The goal is free, so it is reached before any stop past it. NO_GOAL fails both
        // tests.
        let before_stop = if FORWARD {
            goal > b && goal < pos
        } else {
            goal < b && goal > pos
        };
        if before_stop {
            (goal, false)
        } else {
            (
                pos,
                self.data[base + pos / WORD_BITS] >> (pos % WORD_BITS) & 1 == 1,
            )
        }
    }

    /// Recomputes words `ks` of lines `ls` in every stop table.
    fn refresh_stops(
        &self,
        stops: &mut [BitLines; STOP_SLOTS],
        ls: std::ops::RangeInclusive<usize>,
        ks: std::ops::RangeInclusive<usize>,
    ) {
        for l in ls {
            for k in ks.clone() {
                for strict in [false, true] {
                    for forward in [false, true] {
                        let w = self.stop_word(l, k, forward, strict);
                        stops[stop_slot(strict, forward)].data[l * self.words + k] = w;
                    }
                }
            }
        }
    }

    /// Every stop table of these lines, from scratch (border lines stay 0: no scan runs on them).
    pub(super) fn all_stops(&self) -> [BitLines; STOP_SLOTS] {
        let lines = self.lines();
        let mut stops = std::array::from_fn(|_| BitLines {
            words: self.words,
            data: vec![0; self.data.len()],
        });
        if lines > 2 {
            self.refresh_stops(&mut stops, 1..=lines - 2, 0..=self.words - 1);
        }
        stops
    }

    /// The stop tables after bit `b` of line `l` changed: the words that read it.
    pub(super) fn refresh_stops_near(
        &self,
        stops: &mut [BitLines; STOP_SLOTS],
        l: usize,
        b: usize,
    ) {
        let k = b / WORD_BITS;
        let ks = k.saturating_sub(1)..=(k + 1).min(self.words - 1);
        let ls = l.saturating_sub(1).max(1)..=(l + 1).min(self.lines() - 2);
        self.refresh_stops(stops, ls, ks);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Grid;

    #[test]
    fn stop_tables_after_edits_equal_a_fresh_build() {
        let mut rng = crate::rng::Rng::new(3);
        for (w, h) in [(1, 1), (3, 2), (63, 5), (64, 66), (130, 7)] {
            let mut g = Grid::new(w, h).unwrap();
            for _ in 0..400 {
                let (x, y) = (rng.below(w), rng.below(h));
                g.set_blocked(x, y, rng.next_f64() < 0.6);
            }
            let fresh = Grid::from_cells(w, h, g.cells().to_vec()).unwrap();
            assert_eq!(g, fresh, "{w}x{h}");
        }
    }

    #[test]
    fn neighbourhood_bits_are_the_cells() {
        let mut rng = crate::rng::Rng::new(4);
        let (w, h) = (130, 5);
        let mut g = Grid::new(w, h).unwrap();
        for _ in 0..300 {
            g.set_blocked(rng.below(w), rng.below(h), true);
        }
        for y in 0..h as i32 {
            for x in 0..w as i32 {
                let nb = g.neighbourhood(x, y);
                for dy in -1..=1 {
                    for dx in -1..=1 {
                        assert_eq!(nb_free(nb, dx, dy), g.free(x + dx, y + dy), "({x},{y})");
                    }
                }
            }
        }
    }
}

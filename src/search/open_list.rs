//! The exact searches' open list: f buckets in a ring, the current one ordered.

/// An open-list entry. Costs are non-negative, so their IEEE bits order like the numbers:
/// the heap compares integers, not floats. `key` holds f in its high half and the
/// complement of g in its low half, so one 128-bit comparison orders by f, then by the
/// deeper node (larger g).
///
/// The entry also carries the direction of the move that reached the node, in what would
/// be padding: a pop then needs neither the node's cost nor its direction from the node
/// store (a cache miss per expansion on big maps).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct OpenNode {
    /// The bits of f.
    f: u64,
    /// The complement of the bits of g.
    pub(super) not_g: u64,
    pub idx: u32,
    /// The direction of the move from the parent
    /// ([`NO_DIR`](crate::search::searcher::NO_DIR) at the start).
    pub(super) dir: u8,
}

/// Bits of a cost in the 128-bit comparison key.
const COST_BITS: u32 = 64;

impl OpenNode {
    #[inline]
    pub fn new(f: f64, g: f64, idx: u32, dir: u8) -> Self {
        OpenNode {
            f: f.to_bits(),
            not_g: !g.to_bits(),
            idx,
            dir,
        }
    }

    #[inline]
    fn key(&self) -> u128 {
        (self.f as u128) << COST_BITS | self.not_g as u128
    }

    /// Whether `self` comes off the open list before `o`: smallest f first, then the
    /// deeper node (largest g), then the lower index, so ties break the same way on every
    /// platform.
    #[inline(always)]
    fn before(&self, o: &Self) -> bool {
        let (a, b) = (self.key(), o.key());
        a < b || (a == b && self.idx < o.idx)
    }

    /// The order of [`OpenNode::before`] as an ordering (`Less`: comes off first).
    #[inline(always)]
    fn order(&self, o: &Self) -> std::cmp::Ordering {
        (self.key(), self.idx).cmp(&(o.key(), o.idx))
    }
}

/// The open list: the entries of the current f bucket, ordered, and the later buckets as
/// unsorted chains in a ring.
///
/// Bucket `b` holds the entries with `b <= f * BUCKETS_PER_UNIT < b + 1`. Every entry of
/// `now` is in a bucket at most `current`, every other one in a later bucket, so the
/// minimum of `now` is the global minimum by (f, larger g, lower index): exactly the order
/// of one big heap. But a push to a later bucket is an append, and `now` stays as
/// small as a bucket. Entries too far ahead for the ring wait in `far`. Superseded entries
/// stay in and are skipped when they come off (decrease-key, which keeps one entry per
/// node, measured slower: every move must also write the node's position).
///
/// `now` is a vector sorted largest first (a pop takes the last, a push is a binary search
/// and an insert) while it holds at most [`SORTED_MAX`] entries, and a binary heap beyond:
/// sorted, its pops and pushes have no unpredictable branches, which measured faster than
/// a heap alone; the heap beyond the limit keeps a bucket of thousands (A* on losttemple)
/// from moving half of itself on every insert (docs/bench/performance.md, "The open list").
///
/// The later buckets share one pool, appended to in push order, each entry linked to the
/// previous one of its bucket; a slot holds only the index of its last entry. A maze query
/// walks through thousands of buckets of an entry or two, and a vector per slot would make
/// each of them a cold header and a cold buffer. The pool holds what a query pushed and is
/// emptied, not freed, by the next one, so its memory is that of the largest query, never
/// more.
pub(crate) struct OpenList {
    now: Vec<OpenNode>,
    /// Whether `now` is sorted largest first (else it is a binary heap).
    sorted: bool,
    /// Per ring slot: the pool index of its last entry pushed ([`NONE`] when empty).
    heads: Vec<u32>,
    /// The entries of the ring, in push order, each linked to the one pushed before it
    /// into the same slot.
    pool: Vec<Pooled>,
    /// One bit per ring slot: whether it holds entries.
    occupied: Vec<u64>,
    far: Vec<OpenNode>,
    /// The bucket of the heap.
    current: u64,
    /// Entries in the ring.
    pending: usize,
    /// The highest bucket pushed into the ring.
    top: u64,
}

/// The most entries `now` holds sorted; a bigger bucket is a heap. Too small a limit gives
/// back the sorted form's gain, too large one makes each insert move too much; 512 measured
/// best (docs/bench/performance.md, "The open list").
const SORTED_MAX: usize = 512;

/// Buckets per unit of f: fine enough that a bucket holds a few dozen entries on the
/// benchmark maps.
const BUCKETS_PER_UNIT: f64 = 8.0;

/// Buckets in the ring (a power of two): more than the f span of the open list on maps
/// up to 512 a side at [`BUCKETS_PER_UNIT`] (a jump adds at most twice its cost to f);
/// entries beyond it wait in `far`.
const RING: usize = 1 << 14;

/// Bits per occupancy word.
const OCC_BITS: usize = 64;

/// Occupancy words of the ring.
const WORDS: usize = RING / OCC_BITS;

/// No entry (an empty slot, the end of a slot's chain).
const NONE: u32 = u32::MAX;

/// A ring entry and the previous one of its slot.
#[derive(Clone, Copy)]
struct Pooled {
    node: OpenNode,
    next: u32,
}

impl Default for OpenList {
    /// An empty list; the ring is allocated on the first [`OpenList::clear`], so a
    /// searcher that never runs costs nothing.
    fn default() -> Self {
        OpenList {
            now: Vec::new(),
            sorted: true,
            heads: Vec::new(),
            pool: Vec::new(),
            occupied: Vec::new(),
            far: Vec::new(),
            current: 0,
            pending: 0,
            top: 0,
        }
    }
}

#[inline]
fn bucket(e: &OpenNode) -> u64 {
    // Through i64: f is finite and non-negative, and the signed conversion is one
    // instruction where the unsigned one is a branchy sequence on x86-64.
    (f64::from_bits(e.f) * BUCKETS_PER_UNIT) as i64 as u64
}

impl OpenList {
    /// Empties the list, touching only the buckets that hold entries.
    pub(super) fn clear(&mut self) {
        if self.heads.is_empty() {
            self.heads = vec![NONE; RING];
            self.occupied = vec![0; WORDS];
        }
        self.now.clear();
        self.sorted = true;
        self.far.clear();
        // The entries left lie between the current bucket and the highest one pushed
        // (the f span of an open list is small): clear those words, not all 256 (a walk
        // over all of them would weigh on short queries, such as JPS+ on losttemple).
        if self.pending > 0 {
            let (from, to) = (self.current + 1, self.top.max(self.current + 1));
            let words = ((to - from) as usize / OCC_BITS + 2).min(WORDS);
            let mut k = from as usize % RING / OCC_BITS;
            for _ in 0..words {
                let mut w = std::mem::take(&mut self.occupied[k]);
                while w != 0 {
                    let slot = k * OCC_BITS + w.trailing_zeros() as usize;
                    w &= w - 1;
                    self.heads[slot] = NONE;
                }
                k = (k + 1) % WORDS;
            }
            self.pending = 0;
        }
        self.top = 0;
        self.pool.clear();
    }

    #[inline(always)]
    pub(super) fn push(&mut self, n: OpenNode) {
        let b = bucket(&n);
        if self.now.is_empty() && self.pending == 0 && self.far.is_empty() {
            self.current = b;
        }
        if b <= self.current {
            self.push_now(n);
        } else if b - self.current < RING as u64 {
            self.ring_push(b, n);
        } else {
            self.far.push(n);
        }
    }

    #[inline(always)]
    fn ring_push(&mut self, b: u64, n: OpenNode) {
        let slot = b as usize & (RING - 1);
        self.pool.push(Pooled {
            node: n,
            next: self.heads[slot],
        });
        self.heads[slot] = self.pool.len() as u32 - 1;
        self.top = self.top.max(b);
        self.occupied[slot / OCC_BITS] |= 1 << (slot % OCC_BITS);
        self.pending += 1;
    }

    #[inline(always)]
    pub(super) fn pop(&mut self) -> Option<OpenNode> {
        if self.now.is_empty() && !self.advance() {
            return None;
        }
        if self.sorted {
            self.now.pop()
        } else {
            self.heap_pop()
        }
    }

    /// Makes the next non-empty bucket the heap; false when there is none.
    #[cold]
    fn advance(&mut self) -> bool {
        if self.pending == 0 {
            let Some(b) = self.far.iter().map(bucket).min() else {
                return false;
            };
            self.current = b - 1;
            self.refill_from_far();
        }
        // The next occupied slot after the current one, round the ring.
        let from = (self.current as usize + 1) & (RING - 1);
        let mut k = from / OCC_BITS;
        let mut w = self.occupied[k] & (!0u64 << (from % OCC_BITS));
        while w == 0 {
            k = (k + 1) % WORDS;
            w = self.occupied[k];
        }
        let slot = k * OCC_BITS + w.trailing_zeros() as usize;
        let gap = (slot + RING - from) & (RING - 1);
        self.current += gap as u64 + 1;
        self.occupied[k] &= !(1 << (slot % OCC_BITS));
        let mut i = std::mem::replace(&mut self.heads[slot], NONE);
        while i != NONE {
            let e = self.pool[i as usize];
            self.now.push(e.node);
            i = e.next;
        }
        self.pending -= self.now.len();
        if !self.far.is_empty() {
            self.refill_from_far();
        }
        self.sorted = self.now.len() <= SORTED_MAX;
        if self.sorted {
            self.now.sort_unstable_by(|a, b| b.order(a));
        } else {
            for i in (0..self.now.len() / 2).rev() {
                let e = self.now[i];
                self.sift_down(i, e);
            }
        }
        true
    }

    /// Moves the far entries that now fit in the ring into it.
    fn refill_from_far(&mut self) {
        let mut k = 0;
        while k < self.far.len() {
            let b = bucket(&self.far[k]);
            if b - self.current < RING as u64 {
                let e = self.far.swap_remove(k);
                self.ring_push(b, e);
            } else {
                k += 1;
            }
        }
    }

    /// Adds `n` to the current bucket, in its form; a sorted bucket that outgrows
    /// [`SORTED_MAX`] becomes a heap (ascending order is one).
    #[inline(always)]
    fn push_now(&mut self, n: OpenNode) {
        if self.sorted {
            if self.now.len() < SORTED_MAX {
                let at = self.now.partition_point(|e| n.before(e));
                self.now.insert(at, n);
                return;
            }
            self.now.reverse();
            self.sorted = false;
        }
        self.heap_push(n);
    }

    #[inline(always)]
    fn heap_push(&mut self, n: OpenNode) {
        self.now.push(n);
        // On a slice, so the index tests fold into the loop conditions.
        let heap = &mut self.now[..];
        let mut i = heap.len() - 1;
        while i > 0 {
            let p = (i - 1) / 2;
            if !n.before(&heap[p]) {
                break;
            }
            heap[i] = heap[p];
            i = p;
        }
        heap[i] = n;
    }

    #[inline]
    fn sift_down(&mut self, mut i: usize, e: OpenNode) {
        let len = self.now.len();
        loop {
            let mut c = 2 * i + 1;
            if c >= len {
                break;
            }
            if c + 1 < len && self.now[c + 1].before(&self.now[c]) {
                c += 1;
            }
            if !self.now[c].before(&e) {
                break;
            }
            self.now[i] = self.now[c];
            i = c;
        }
        self.now[i] = e;
    }

    #[inline(always)]
    fn heap_pop(&mut self) -> Option<OpenNode> {
        let last = self.now.pop()?;
        let heap = &mut self.now[..];
        let len = heap.len();
        if len == 0 {
            return Some(last);
        }
        let top = heap[0];
        // Move the hole down to a leaf along the smaller children, then sift `last` up
        // from there: fewer comparisons than a plain sift-down, as in the std heap.
        let mut i = 0;
        loop {
            let c = 2 * i + 1;
            if c >= len {
                break;
            }
            let c = if c + 1 < len && heap[c + 1].before(&heap[c]) {
                c + 1
            } else {
                c
            };
            heap[i] = heap[c];
            i = c;
        }
        while i > 0 {
            let p = (i - 1) / 2;
            if !last.before(&heap[p]) {
                break;
            }
            heap[i] = heap[p];
            i = p;
        }
        heap[i] = last;
        Some(top)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_open_list_keeps_no_buffer_larger_than_its_largest_query() {
        // Each round: a big bucket, then one entry in a bucket not used before.
        const BIG: usize = 1000;
        let mut open = OpenList::default();
        for round in 0..20 {
            open.clear();
            let one = |f: f64| OpenNode::new(f, 0.0, 0, 0);
            open.push(one(0.0));
            for _ in 0..BIG {
                open.push(one(1.0));
            }
            open.push(one(2.0 + round as f64));
            while open.pop().is_some() {}
        }
        let kept = open.pool.capacity() + open.now.capacity() + open.far.capacity();
        assert!(
            kept < 3 * BIG,
            "{kept} entries of capacity in the open list"
        );
    }

    #[test]
    fn the_open_list_pops_in_the_order_of_one_heap() {
        // Pushes and pops interleaved, some buckets past the sorted limit, against the
        // minimum by (f, larger g, lower index) of what was pushed.
        let mut rng = crate::rng::Rng::new(3);
        let mut open = OpenList::default();
        for round in 0..4 {
            open.clear();
            let mut reference: Vec<OpenNode> = Vec::new();
            let big = round % 2 == 1;
            for step in 0..6000 {
                if rng.next_f64() < 0.55 || reference.is_empty() {
                    // Costs on a coarse grid, so f and g tie often.
                    let f = (rng.below(if big { 4 } else { 400 }) as f64) / 4.0;
                    let g = f - rng.below(3) as f64 / 2.0;
                    let e = OpenNode::new(f, g.max(0.0), step, 0);
                    open.push(e);
                    reference.push(e);
                } else {
                    let k = (0..reference.len())
                        .min_by(|&a, &b| reference[a].order(&reference[b]))
                        .unwrap();
                    assert_eq!(open.pop(), Some(reference.swap_remove(k)));
                }
            }
        }
    }

    #[test]
    fn a_cleared_list_keeps_nothing_of_the_last_query() {
        // Queries stopped half way, with entries left in the ring (some slots reused round
        // it) and in `far`; the next query must pop exactly its own entries, in order.
        let mut rng = crate::rng::Rng::new(5);
        let mut open = OpenList::default();
        let f_max = 3 * (RING as u32) / BUCKETS_PER_UNIT as u32;
        for round in 0..6 {
            open.clear();
            for step in 0..400 {
                let f = rng.below(f_max) as f64 + round as f64;
                open.push(OpenNode::new(f, 0.0, 1_000_000 + step, 0));
            }
            for _ in 0..150 {
                open.pop();
            }
            open.clear();
            let mut mine: Vec<OpenNode> = (0..60)
                .map(|k| OpenNode::new(rng.below(f_max) as f64, 0.0, k, 0))
                .collect();
            for &e in &mine {
                open.push(e);
            }
            let popped: Vec<OpenNode> = std::iter::from_fn(|| open.pop()).collect();
            mine.sort_by(|a, b| a.order(b));
            assert_eq!(popped, mine, "round {round}");
        }
    }
}

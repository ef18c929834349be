//! [`Refinement`]: which cells of a fine grid to compute so that the class
//! picture equals the fully computed one, computing cells only along the
//! boundaries between classes.
//!
//! The grid is `width × height` cells, cell `(x, y)` at index
//! `y · width + x`. Every `stride_x`-th column and `stride_y`-th row meet
//! in a *coarse* cell; the coarse cells are computed first and each stands
//! for the fine cells nearest to it (its *block*). Then two rules ask for
//! fine cells as results arrive:
//!
//! - **Bisection** along the coarse grid lines: on the segment between two
//!   neighbouring coarse cells, two computed cells of different classes with
//!   no computed cell between them ask for the cell halfway. This ends in
//!   two adjacent cells of different classes (a boundary edge) within
//!   log2(stride) steps.
//! - **Tracing**: two adjacent computed cells of different classes ask for
//!   the four cells beside them along their common edge. Every boundary
//!   edge that shares a corner with this one lies between two of these six
//!   cells, so from one edge the whole boundary curve is followed (through
//!   its corners), and every cell on either side of it is computed.
//!
//! The **picture** ([`Refinement::image`]): a computed cell shows its class;
//! any other cell the class of the computed cells of its block that it
//! reaches first (a breadth-first fill from them, within the block). When
//! the boundaries are traced, the cells a fill reaches in a block are cut off
//! by computed cells of their own class, so the picture is the full grid's.
//! What it can miss: a boundary curve that crosses no segment between two
//! coarse cells of different classes — a patch of another class between the
//! coarse grid lines, or one that crosses a segment twice.
//!
//! Pure logic over cell indices and a class type: no clock, no threads.

use std::collections::VecDeque;

/// What is known of a cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Slot<C> {
    /// Not asked for.
    Unknown,
    /// Asked for, waiting to be handed out.
    Pending,
    /// Handed out, not computed yet.
    Out,
    /// Computed.
    Known(C),
}

/// The refinement of one grid; see the module documentation.
#[derive(Clone, Debug)]
pub struct Refinement<C> {
    width: usize,
    height: usize,
    stride: [usize; 2],
    slots: Vec<Slot<C>>,
    /// Asked for and not handed out yet, in order.
    pending: VecDeque<usize>,
    /// Handed out and not recorded yet.
    out: usize,
    coarse_left: usize,
    computed: usize,
    asked: usize,
}

impl<C: Copy + PartialEq> Refinement<C> {
    /// A `width × height` grid with coarse cells every `stride_x` columns
    /// and `stride_y` rows (strides below 1 count as 1), the coarse cells
    /// asked for: coarse rows at even coarse indices first, then the odd
    /// ones (which then lie between computed rows).
    pub fn new(width: usize, height: usize, stride_x: usize, stride_y: usize) -> Refinement<C> {
        let stride = [stride_x.max(1), stride_y.max(1)];
        let mut r = Refinement {
            width,
            height,
            stride,
            slots: vec![Slot::Unknown; width * height],
            pending: VecDeque::new(),
            out: 0,
            coarse_left: 0,
            computed: 0,
            asked: 0,
        };
        let rows: Vec<usize> = (0..height).step_by(stride[1]).collect();
        let (even, odd): (Vec<_>, Vec<_>) = rows.iter().enumerate().partition(|(j, _)| j % 2 == 0);
        for (_, &y) in even.iter().chain(&odd) {
            for x in (0..width).step_by(stride[0]) {
                r.ask(x, y);
            }
        }
        r.coarse_left = r.asked;
        r
    }

    /// Width and height.
    pub fn size(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    /// Whether cell `(x, y)` is a coarse cell.
    pub fn is_coarse(&self, x: usize, y: usize) -> bool {
        x.is_multiple_of(self.stride[0]) && y.is_multiple_of(self.stride[1])
    }

    /// The coarse cell whose block holds `(x, y)`: the nearest one (halves
    /// round up), within the grid.
    pub fn coarse_of(&self, x: usize, y: usize) -> (usize, usize) {
        let near = |v: usize, s: usize, n: usize| {
            let last = (n - 1) / s * s;
            ((v + s / 2) / s * s).min(last)
        };
        (
            near(x, self.stride[0], self.width),
            near(y, self.stride[1], self.height),
        )
    }

    fn ask(&mut self, x: usize, y: usize) {
        if x < self.width && y < self.height {
            let i = y * self.width + x;
            if self.slots[i] == Slot::Unknown {
                self.slots[i] = Slot::Pending;
                self.pending.push_back(i);
                self.asked += 1;
            }
        }
    }

    /// Hands out up to `max` cells asked for, in order.
    pub fn take(&mut self, max: usize) -> Vec<usize> {
        let n = max.min(self.pending.len());
        self.out += n;
        let cells: Vec<usize> = self.pending.drain(..n).collect();
        for &i in &cells {
            self.slots[i] = Slot::Out;
        }
        cells
    }

    /// Cells handed out that will not be answered (their worker failed):
    /// they go first again.
    pub fn put_back(&mut self, cells: &[usize]) {
        for &i in cells.iter().rev() {
            if self.slots.get(i) == Some(&Slot::Out) {
                self.slots[i] = Slot::Pending;
                self.pending.push_front(i);
                self.out = self.out.saturating_sub(1);
            }
        }
    }

    /// Cells asked for and not handed out.
    pub fn pending(&self) -> usize {
        self.pending.len()
    }

    /// The class of cell `i` (handed out by [`Refinement::take`]) is
    /// `class`: the cells it asks for join the queue. A cell not handed
    /// out, or recorded already, is ignored.
    pub fn record(&mut self, i: usize, class: C) {
        if self.slots.get(i) != Some(&Slot::Out) {
            return;
        }
        self.slots[i] = Slot::Known(class);
        self.out = self.out.saturating_sub(1);
        self.computed += 1;
        let (x, y) = (i % self.width, i / self.width);
        if self.is_coarse(x, y) {
            self.coarse_left -= 1;
        }
        self.bisect(x, y, class);
        self.trace(x, y, class);
    }

    fn known(&self, x: usize, y: usize) -> Option<C> {
        match self.slots[y * self.width + x] {
            Slot::Known(c) => Some(c),
            _ => None,
        }
    }

    /// The bisection rule at the new cell `(x, y)`, on the coarse row and
    /// column through it.
    fn bisect(&mut self, x: usize, y: usize, class: C) {
        let [sx, sy] = self.stride;
        let mut asks = Vec::new();
        if y.is_multiple_of(sy) {
            for dir in [-1isize, 1] {
                if let Some(o) = self.nearest_known(x, dir, sx, self.width, |v| (v, y)) {
                    if self.known(o, y) != Some(class) && o.abs_diff(x) >= 2 {
                        asks.push(((x + o) / 2, y));
                    }
                }
            }
        }
        if x.is_multiple_of(sx) {
            for dir in [-1isize, 1] {
                if let Some(o) = self.nearest_known(y, dir, sy, self.height, |v| (x, v)) {
                    if self.known(x, o) != Some(class) && o.abs_diff(y) >= 2 {
                        asks.push((x, (y + o) / 2));
                    }
                }
            }
        }
        for (ax, ay) in asks {
            self.ask(ax, ay);
        }
    }

    /// Walking from `v` in direction `dir` along a line of `n` cells
    /// (`at(v)` the cell), the first computed cell, not beyond the next
    /// coarse grid line (a multiple of `stride`).
    fn nearest_known(
        &self,
        v: usize,
        dir: isize,
        stride: usize,
        n: usize,
        at: impl Fn(usize) -> (usize, usize),
    ) -> Option<usize> {
        let mut w = v;
        loop {
            w = w.checked_add_signed(dir).filter(|&w| w < n)?;
            let (cx, cy) = at(w);
            if self.known(cx, cy).is_some() {
                return Some(w);
            }
            if w.is_multiple_of(stride) {
                return None;
            }
        }
    }

    /// The tracing rule at the new cell `(x, y)`: for each computed
    /// neighbour of another class, the four cells beside the pair.
    fn trace(&mut self, x: usize, y: usize, class: C) {
        let mut asks = Vec::new();
        for (nx, ny) in self.neighbours(x, y) {
            if self.known(nx, ny).is_some_and(|c| c != class) {
                if ny == y {
                    for (ax, ay) in [(x, y.wrapping_sub(1)), (x, y + 1)] {
                        asks.push((ax, ay));
                        asks.push((nx, ay));
                    }
                } else {
                    for (ax, ay) in [(x.wrapping_sub(1), y), (x + 1, y)] {
                        asks.push((ax, ay));
                        asks.push((ax, ny));
                    }
                }
            }
        }
        for (ax, ay) in asks {
            self.ask(ax, ay);
        }
    }

    /// The 4-neighbours of `(x, y)` inside the grid.
    fn neighbours(&self, x: usize, y: usize) -> impl Iterator<Item = (usize, usize)> {
        let (w, h) = (self.width, self.height);
        [
            (x.wrapping_sub(1), y),
            (x + 1, y),
            (x, y.wrapping_sub(1)),
            (x, y + 1),
        ]
        .into_iter()
        .filter(move |&(a, b)| a < w && b < h)
    }

    /// The picture: each cell's class, computed or filled within its block
    /// (module documentation); None in a block with nothing computed yet.
    pub fn image(&self) -> Vec<Option<C>> {
        let mut image: Vec<Option<C>> = self
            .slots
            .iter()
            .map(|s| match s {
                Slot::Known(c) => Some(*c),
                _ => None,
            })
            .collect();
        let mut queue: VecDeque<usize> = (0..image.len()).filter(|&i| image[i].is_some()).collect();
        while let Some(i) = queue.pop_front() {
            let (x, y) = (i % self.width, i / self.width);
            let block = self.coarse_of(x, y);
            for (a, b) in self.neighbours(x, y) {
                let j = b * self.width + a;
                if image[j].is_none() && self.coarse_of(a, b) == block {
                    image[j] = image[i];
                    queue.push_back(j);
                }
            }
        }
        image
    }

    /// The computed class of cell `i`.
    pub fn class(&self, i: usize) -> Option<C> {
        match self.slots.get(i)? {
            Slot::Known(c) => Some(*c),
            _ => None,
        }
    }

    /// Whether cell `i` has been asked for (computed or not).
    pub fn was_asked(&self, i: usize) -> bool {
        matches!(
            self.slots.get(i),
            Some(Slot::Pending | Slot::Out | Slot::Known(_))
        )
    }

    /// Every coarse cell is computed.
    pub fn coarse_done(&self) -> bool {
        self.coarse_left == 0
    }

    /// Nothing more to compute: the picture is final.
    pub fn is_complete(&self) -> bool {
        self.pending.is_empty() && self.out == 0
    }

    /// Cells computed.
    pub fn computed(&self) -> usize {
        self.computed
    }

    /// Cells asked for so far (computed or not).
    pub fn asked(&self) -> usize {
        self.asked
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 41 × 51 cells, coarse every 8 columns and 10 rows (the page's map
    /// has the same strides).
    const W: usize = 41;
    const H: usize = 51;
    const SX: usize = 8;
    const SY: usize = 10;

    /// A class field with curved boundaries wider than a coarse cell: an
    /// ellipse (1) and a corner cut off by a diagonal (2) in 0.
    fn field(x: usize, y: usize) -> u8 {
        let (fx, fy) = (x as f64, y as f64);
        if ((fx - 17.0) / 11.5).powi(2) + ((fy - 22.0) / 14.5).powi(2) < 1.0 {
            1
        } else if 1.3 * fx + fy > 68.0 {
            2
        } else {
            0
        }
    }

    /// Runs a refinement of `f` to the end, `batch` cells at a time, as
    /// a pool of workers would; also checks that nothing is handed out twice.
    fn run(f: impl Fn(usize, usize) -> u8, batch: usize) -> Refinement<u8> {
        let mut r = Refinement::new(W, H, SX, SY);
        let mut seen = vec![false; W * H];
        while !r.is_complete() {
            let cells = r.take(batch);
            assert!(!cells.is_empty(), "incomplete with nothing to hand out");
            for i in cells {
                assert!(!seen[i], "cell {i} handed out twice");
                seen[i] = true;
                r.record(i, f(i % W, i / W));
            }
        }
        r
    }

    /// Whether `(x, y)` has a 4-neighbour of another class in `f`.
    fn at_change(f: &impl Fn(usize, usize) -> u8, x: usize, y: usize) -> bool {
        let c = f(x, y);
        [
            (x.wrapping_sub(1), y),
            (x + 1, y),
            (x, y.wrapping_sub(1)),
            (x, y + 1),
        ]
        .into_iter()
        .any(|(a, b)| a < W && b < H && f(a, b) != c)
    }

    /// Chebyshev distance from `(x, y)` to the nearest cell at a class change.
    fn distance_to_change(f: &impl Fn(usize, usize) -> u8, x: usize, y: usize) -> usize {
        let mut best = usize::MAX;
        for b in 0..H {
            for a in 0..W {
                if at_change(f, a, b) {
                    best = best.min(a.abs_diff(x).max(b.abs_diff(y)));
                }
            }
        }
        best
    }

    #[test]
    fn the_coarse_cells_go_first_even_rows_before_odd() {
        let mut r: Refinement<u8> = Refinement::new(W, H, SX, SY);
        let first = r.take(usize::MAX);
        let xy: Vec<(usize, usize)> = first.iter().map(|i| (i % W, i / W)).collect();
        // 6 × 6 coarse cells: rows 0, 20, 40, then 10, 30, 50.
        assert_eq!(xy.len(), 36);
        let rows: Vec<usize> = xy.iter().step_by(6).map(|p| p.1).collect();
        assert_eq!(rows, [0, 20, 40, 10, 30, 50]);
        assert!(xy.iter().all(|&(x, y)| r.is_coarse(x, y)));
        assert!(!r.coarse_done() && !r.is_complete());
    }

    #[test]
    fn a_fine_cell_away_from_any_boundary_is_never_asked_for() {
        let r = run(field, 4);
        let reach = SX.max(SY) / 2;
        let mut away = 0;
        for y in 0..H {
            for x in 0..W {
                let d = distance_to_change(&field, x, y);
                let asked = r.was_asked(y * W + x);
                if !r.is_coarse(x, y) && d > reach {
                    away += 1;
                    assert!(!asked, "({x}, {y}) is {d} cells from a class change");
                }
            }
        }
        // Most of the grid is away from the boundaries, and only a fraction
        // of it was computed.
        assert!(away > W * H / 4, "{away}");
        assert!(
            r.computed() < W * H * 2 / 5,
            "{} of {}",
            r.computed(),
            W * H
        );
    }

    #[test]
    fn every_fine_cell_next_to_a_class_change_is_computed() {
        for batch in [1, 5, 64] {
            let r = run(field, batch);
            for y in 0..H {
                for x in 0..W {
                    if at_change(&field, x, y) {
                        assert_eq!(r.class(y * W + x), Some(field(x, y)), "({x}, {y})");
                    }
                }
            }
        }
    }

    #[test]
    fn the_picture_equals_the_full_grid() {
        let r = run(field, 3);
        let image = r.image();
        for y in 0..H {
            for x in 0..W {
                assert_eq!(image[y * W + x], Some(field(x, y)), "({x}, {y})");
            }
        }
        // A field of one class: the coarse cells alone, the picture uniform.
        let r = run(|_, _| 7, 8);
        assert_eq!(r.computed(), 36);
        assert!(r.image().iter().all(|c| *c == Some(7)));
    }

    #[test]
    fn before_refinement_each_coarse_cell_stands_for_its_block() {
        let mut r = Refinement::new(W, H, SX, SY);
        for i in r.take(usize::MAX) {
            r.record(i, (i % W / SX + i / W / SY) as u8);
        }
        assert!(r.coarse_done());
        let image = r.image();
        for (x, y) in [(3, 4), (4, 5), (12, 14), (40, 50), (37, 46)] {
            let (cx, cy) = r.coarse_of(x, y);
            assert_eq!(
                image[y * W + x],
                Some((cx / SX + cy / SY) as u8),
                "({x}, {y})"
            );
        }
        assert_eq!(r.coarse_of(3, 4), (0, 0));
        assert_eq!(r.coarse_of(4, 5), (8, 10), "halves round up");
        assert_eq!(r.coarse_of(40, 50), (40, 50));
    }

    #[test]
    fn cells_of_a_failed_worker_go_first_again_and_strays_are_ignored() {
        let mut r: Refinement<u8> = Refinement::new(W, H, SX, SY);
        let lost = r.take(2);
        let next = r.take(1);
        r.put_back(&lost);
        assert_eq!(r.take(2), lost, "handed out again, first");
        // A cell not handed out, or recorded twice, changes nothing.
        let waiting = r.take(0);
        assert!(waiting.is_empty());
        r.record(W * H - 1, 1);
        assert_eq!(r.class(W * H - 1), None);
        r.record(next[0], 1);
        r.record(next[0], 2);
        assert_eq!(r.class(next[0]), Some(1));
        assert_eq!(r.computed(), 1);
        // An empty grid is complete at once.
        assert!(Refinement::<u8>::new(0, 0, 2, 2).is_complete());
    }
}

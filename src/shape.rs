//! Domains of any shape: the sampler fills only the inside of a [`Shape`] (polygons with holes,
//! a mask, or in Rust any `Fn(x, y) -> bool`), every piece of it seeded.
//!
//! A shape is turned, when the sampler is built, into a table of cells over the domain
//! ([`Region`]): each cell is outside, inside or on the outline. A candidate in an inside or
//! outside cell is settled by one look-up. One in an outline cell starts from the side its
//! cell's centre is on and counts the cell's edges that the segment from the centre to it
//! crosses, so the cost of a candidate does not grow with the polygon's vertices (cells are
//! r/2 to r wide, finer where edges are short). A point exactly on an edge, and a cell whose
//! centre an edge passes through, take the rule below over the edges of their row of cells.
//! A mask's cells are its pixels, each inside or outside.
//!
//! ```text
//!   inside(x, y) = the horizontal ray from (x, y) to +x crosses the rings an odd number of
//!                  times, an edge (a, b) counting when a.y ≤ y < b.y or b.y ≤ y < a.y
//! ```
//!
//! So the outline is half-open like the domain `[0, width) × [0, height)`: a point on a left
//! or bottom edge of a square is inside, on a right or top edge outside, and along an edge two
//! polygons share, exactly one of them holds it. A ring that crosses itself is not refused: the
//! even-odd rule says what it holds (a pentagram's star has its centre outside).
//!
//! The pieces (connected cells of the table: the letters of a word, islands) each get a seed
//! when nothing is active ([`Driver`](crate::driver::Driver)'s gap step), placed at random in
//! the piece from the sampler's generator, so every piece fills without the caller's seeds and
//! the same seed gives the same set.

use alloc::sync::Arc;
use alloc::vec::Vec;

use crate::error::Error;

/// A domain's shape: what [`Options::build_within`](crate::Options::build_within) fills.
///
/// ```
/// use poisson_tree::{Options, Shape};
/// // A 100 × 100 square with a 40 × 40 hole, as GeoJSON writes a polygon (outer ring, then holes).
/// let square = vec![[0.0, 0.0], [100.0, 0.0], [100.0, 100.0], [0.0, 100.0]];
/// let hole = vec![[30.0, 30.0], [70.0, 30.0], [70.0, 70.0], [30.0, 70.0]];
/// let shape = Shape::polygon(vec![square, hole]);
/// let mut s = Options::new(100.0, 100.0, 3.0).seed(1).build_within(&shape)?;
/// s.fill();
/// assert!(s.positions_xy().iter().all(|&[x, y]| !(30.0..70.0).contains(&x) || !(30.0..70.0).contains(&y)));
/// # Ok::<(), poisson_tree::Error>(())
/// ```
#[derive(Clone)]
pub struct Shape {
    kind: Kind,
}

#[derive(Clone)]
enum Kind {
    /// Polygons, each rings (outer first, then holes); every vertex `[x, y]`.
    Polygons(Vec<Vec<Vec<[f64; 2]>>>),
    /// `cols × rows` values, row-major, row 0 along `y = 0`.
    Mask {
        cols: usize,
        rows: usize,
        data: Vec<u8>,
        threshold: u8,
    },
    /// A closure: inside where it returns true.
    Fn(Arc<dyn Fn(f64, f64) -> bool + Send + Sync>),
}

impl core::fmt::Debug for Shape {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match &self.kind {
            Kind::Polygons(p) => write!(f, "Shape::polygons({} polygons)", p.len()),
            Kind::Mask { cols, rows, .. } => write!(f, "Shape::mask({cols} x {rows})"),
            Kind::Fn(_) => f.write_str("Shape::from_fn(..)"),
        }
    }
}

impl Shape {
    /// One polygon: its rings as GeoJSON writes them, the outer ring then its holes; closed
    /// (last vertex = first) or not, either winding. Inside by the even-odd rule (module docs).
    pub fn polygon(rings: Vec<Vec<[f64; 2]>>) -> Shape {
        Shape::polygons(alloc::vec![rings])
    }

    /// Several polygons (a GeoJSON MultiPolygon): each its rings, outer first.
    pub fn polygons(polygons: Vec<Vec<Vec<[f64; 2]>>>) -> Shape {
        Shape {
            kind: Kind::Polygons(polygons),
        }
    }

    /// A raster stretched over the domain: `cols × rows` values row-major, row 0 at `y = 0`;
    /// inside where a value is at least `threshold` (1 to 255: a 0/1 mask takes 1).
    pub fn mask(cols: usize, rows: usize, data: Vec<u8>, threshold: u8) -> Shape {
        Shape {
            kind: Kind::Mask {
                cols,
                rows,
                data,
                threshold,
            },
        }
    }

    /// Whether it is a closure's ([`from_fn`](Shape::from_fn)).
    pub(crate) fn is_fn(&self) -> bool {
        matches!(self.kind, Kind::Fn(_))
    }

    /// Inside where `inside(x, y)` is true. The sampler calls it for every candidate; its pieces
    /// are not known, so only the first seed is automatic (add one per piece with
    /// [`Sampler::add_seed`](crate::Sampler::add_seed)), and `maximal` is refused with it.
    pub fn from_fn(inside: impl Fn(f64, f64) -> bool + Send + Sync + 'static) -> Shape {
        Shape {
            kind: Kind::Fn(Arc::new(inside)),
        }
    }
}

/// A cell of the table: outside, inside, on the outline with its centre inside or outside, or
/// on the outline with an edge through its centre and through each of [`SPOTS`] (the row's
/// rule decides there).
const OUT: u8 = 0;
const IN: u8 = 1;
const EDGE_IN: u8 = 2;
const EDGE_OUT: u8 = 3;
const EDGE: u8 = 4;
/// Inside, and so is every cell within the reach of a candidate of a point here
/// (`Region::deep`): the step tests none of such a point's candidates.
const DEEP: u8 = 5;
/// On the outline, an edge through its centre: `ALT + 2k + inside` for the first of [`SPOTS`]
/// clear of the edges, `k`, and its side, which a candidate starts from as from a centre.
const ALT: u8 = 6;
/// Where in an outline cell (fractions of its sides) to start when an edge passes through its
/// centre. The row's rule reads every edge of the row: a comb's row has two a tooth, and a
/// grid whose centres fall on the teeth's edges sent many candidates there.
const SPOTS: [(f64, f64); 4] = [(0.25, 0.25), (0.75, 0.75), (0.25, 0.75), (0.75, 0.25)];

/// The most cells a polygon's table has (13 bytes each: its state, its edges' start, its piece).
const MOST_CELLS: usize = 1 << 18;

/// A shape laid over a domain: its cell table, the edges by row, its pieces (module docs).
#[derive(Clone)]
pub(crate) struct Region {
    w: f64,
    h: f64,
    cols: usize,
    rows: usize,
    /// Cells per unit of x and of y.
    sx: f64,
    sy: f64,
    /// OUT, IN or EDGE, row-major.
    state: Vec<u8>,
    /// The edges whose y-range meets row j: `row_edges[row_start[j]..row_start[j + 1]]`.
    row_start: Vec<u32>,
    row_edges: Vec<u32>,
    /// The edges through cell k: `cell_edges[cell_start[k]..cell_start[k + 1]]`.
    cell_start: Vec<u32>,
    cell_edges: Vec<u32>,
    /// Each edge `[ax, ay, bx, by]`: a polygon's, or a mask's outline between pixels.
    pub(crate) edges: Vec<[f64; 4]>,
    /// The runs of cells not outside, row by row: row j's are `runs[run_start[j]..run_start[j + 1]]`,
    /// each `[first column, last column + 1, piece, row]`.
    run_start: Vec<u32>,
    runs: Vec<[u32; 4]>,
    /// Each piece's runs: piece p's are `piece_runs[piece_start[p]..piece_start[p + 1]]` (indices
    /// into `runs`).
    piece_start: Vec<u32>,
    piece_runs: Vec<u32>,
    /// Each polygon's outer ring: the range of its edges in `edges`, and its bounding box
    /// `[x0, y0, x1, y1]` (none for a mask).
    outer: Vec<(core::ops::Range<usize>, [f64; 4])>,
    fun: Option<Arc<dyn Fn(f64, f64) -> bool + Send + Sync>>,
    /// How far from a DEEP cell's points every spot is inside (0: no cell is DEEP).
    deep_reach: f64,
}

/// `Vec::with_capacity`, or the bytes it asked for.
fn room<T>(n: usize) -> Result<Vec<T>, Error> {
    let mut v = Vec::new();
    v.try_reserve_exact(n)
        .map_err(|_| Error::OutOfMemory(n.saturating_mul(size_of::<T>())))?;
    Ok(v)
}

impl Region {
    /// The shape over the domain `w × h` sampled at radius `r`: checked (the errors name the
    /// ring and vertex), then laid out.
    #[cfg_attr(pt_size, optimize(size))]
    pub(crate) fn new(shape: &Shape, w: f64, h: f64, r: f64, r_max: f64) -> Result<Region, Error> {
        let mut g = match &shape.kind {
            Kind::Polygons(polygons) => Region::polygons(polygons, w, h, r)?,
            Kind::Mask {
                cols,
                rows,
                data,
                threshold,
            } => return Region::mask(*cols, *rows, data, *threshold, (w, h), r_max),
            Kind::Fn(f) => {
                // One cell, one piece: the first seed is tried anywhere in the domain.
                let mut g = Region::empty(w, h, 1, 1)?;
                g.state[0] = IN;
                g.pieces()?;
                g.fun = Some(f.clone());
                return Ok(g);
            }
        };
        g.mark_deep(2.0 * r_max)?;
        Ok(g)
    }

    /// Mark DEEP the inside cells every spot within `reach` of which is inside: those whose
    /// square of `m` cells each way (`reach` in cells, plus one for the spot's place in its
    /// cell) holds no cell that is not inside and stays in the table. Row by row, a window of
    /// `2m + 1` rows sliding down: per column, how many of the window's rows have a cell not
    /// inside within `m` columns of it. So it takes two rows' worth of memory, not a table the
    /// size of the grid's (a prefix-sum table of 4 bytes a cell raised wasm memory's high-water
    /// mark by that for good: docs/history.md).
    #[cfg_attr(pt_size, optimize(size))]
    fn mark_deep(&mut self, reach: f64) -> Result<(), Error> {
        let (cols, rows) = (self.cols, self.rows);
        let m = crate::math::ceil(reach * self.sx.max(self.sy)) as usize + 1;
        if 2 * m + 1 > cols.min(rows) {
            return Ok(());
        }
        let mut near: Vec<u32> = room(cols)?;
        near.resize(cols, 0);
        let mut row: Vec<bool> = room(cols)?;
        row.resize(cols, false);
        for j in 0..2 * m {
            near_row(
                &self.state[j * cols..(j + 1) * cols],
                m,
                &mut row,
                &mut near,
                1,
            );
        }
        for j in m..rows - m {
            near_row(
                &self.state[(j + m) * cols..(j + m + 1) * cols],
                m,
                &mut row,
                &mut near,
                1,
            );
            let marks = &mut self.state[j * cols + m..(j + 1) * cols - m];
            for (cell, &n) in marks.iter_mut().zip(&near[m..cols - m]) {
                if n == 0 {
                    *cell = DEEP;
                }
            }
            near_row(
                &self.state[(j - m) * cols..(j - m + 1) * cols],
                m,
                &mut row,
                &mut near,
                u32::MAX,
            );
        }
        self.deep_reach = reach;
        Ok(())
    }

    /// Whether every candidate of a point at `p` with radius `r` (within `2r` of it) is inside:
    /// its cell is DEEP, for a reach of at least `2r`.
    #[inline(always)]
    pub(crate) fn deep(&self, (x, y): (f64, f64), r: f64) -> bool {
        if 2.0 * r > self.deep_reach || self.fun.is_some() {
            return false;
        }
        let (i, j) = self.cell(x, y);
        self.state[j * self.cols + i] == DEEP
    }

    fn empty(w: f64, h: f64, cols: usize, rows: usize) -> Result<Region, Error> {
        let n = cols * rows;
        let mut state = room(n)?;
        state.resize(n, OUT);
        Ok(Region {
            w,
            h,
            cols,
            rows,
            sx: cols as f64 / w,
            sy: rows as f64 / h,
            state,
            row_start: Vec::new(),
            row_edges: Vec::new(),
            cell_start: Vec::new(),
            cell_edges: Vec::new(),
            edges: Vec::new(),
            run_start: Vec::new(),
            runs: Vec::new(),
            piece_start: Vec::new(),
            piece_runs: Vec::new(),
            outer: Vec::new(),
            fun: None,
            deep_reach: 0.0,
        })
    }

    /// The inside's area, for choosing a count's radius: a mask's inside pixels; a polygon's
    /// inside length along four lines a row of cells, from its crossings (counted as cells
    /// were, a thin shape was many times over); a closure's, the domain's.
    #[cfg_attr(pt_size, optimize(size))]
    pub(crate) fn area(&self) -> f64 {
        if self.fun.is_some() {
            return self.w * self.h;
        }
        let cell = 1.0 / (self.sx * self.sy);
        if self.row_start.is_empty() {
            return cell * self.state.iter().filter(|&&c| c != OUT).count() as f64;
        }
        let mut xs = Vec::new();
        let mut area = 0.0;
        for j in 0..self.rows {
            for k in 0..4 {
                let y = (j as f64 + (k as f64 + 0.5) / 4.0) / self.sy;
                self.crossings_along(j, y, &mut xs);
                area += xs.chunks_exact(2).map(|p| p[1] - p[0]).sum::<f64>() * 0.25 / self.sy;
            }
        }
        area
    }

    /// Bytes held.
    pub(crate) fn bytes(&self) -> usize {
        self.state.capacity()
            + 4 * (self.row_start.capacity()
                + self.row_edges.capacity()
                + self.cell_start.capacity()
                + self.cell_edges.capacity()
                + self.run_start.capacity()
                + 4 * self.runs.capacity()
                + self.piece_start.capacity()
                + self.piece_runs.capacity())
            + 32 * self.edges.capacity()
            + size_of::<(core::ops::Range<usize>, [f64; 4])>() * self.outer.capacity()
    }

    /// The cell of an in-domain position.
    #[inline(always)]
    fn cell(&self, x: f64, y: f64) -> (usize, usize) {
        (
            ((x * self.sx) as usize).min(self.cols - 1),
            ((y * self.sy) as usize).min(self.rows - 1),
        )
    }

    /// Whether `(x, y)` is in the domain and inside the shape (module docs). Out of line: the
    /// step's loops share one copy; inlined there, it took registers from the hot loops of
    /// samplers with no shape (docs/performance.md, Shapes), and a DEEP cell's point calls it
    /// for none of its candidates anyway.
    #[inline(never)]
    pub(crate) fn contains(&self, x: f64, y: f64) -> bool {
        if !(x >= 0.0 && x < self.w && y >= 0.0 && y < self.h) {
            return false;
        }
        if let Some(f) = &self.fun {
            return f(x, y);
        }
        let (i, j) = self.cell(x, y);
        match self.state[j * self.cols + i] {
            OUT => false,
            IN | DEEP => true,
            _ => self.outline(i, j, x, y),
        }
    }

    /// The side of `p` in outline cell `(i, j)`: its centre's, flipped by each of the cell's
    /// edges the segment from the centre to `p` crosses (module docs). Out of line: only an
    /// outline cell's candidates come here.
    #[inline(never)]
    fn outline(&self, i: usize, j: usize, x: f64, y: f64) -> bool {
        let k = j * self.cols + i;
        let state = self.state[k];
        if state == EDGE {
            return self.crossings(j, x, y, |_| true);
        }
        let (c, side) = match state.checked_sub(ALT) {
            Some(s) => (self.at(i, j, SPOTS[usize::from(s / 2)]), s % 2 == 1),
            None => (self.at(i, j, (0.5, 0.5)), state == EDGE_IN),
        };
        let mut inside = side;
        let (a, b) = (self.cell_start[k] as usize, self.cell_start[k + 1] as usize);
        for &e in &self.cell_edges[a..b] {
            let [ax, ay, bx, by] = self.edges[e as usize];
            let op = orient((ax, ay), (bx, by), (x, y));
            if op == 0.0 && x >= ax.min(bx) && x <= ax.max(bx) && y >= ay.min(by) && y <= ay.max(by)
            {
                // On the edge: the half-open rule decides, as for the point just off it.
                return self.on_edge(k, c, side, (x, y));
            }
            // The ends on either side of the centre's line to p (an end on it counts as on the
            // negative side, for both its edges: a vertex on the line is crossed once or not),
            // and the centre and p on either side of the edge.
            if (orient(c, (x, y), (ax, ay)) > 0.0) != (orient(c, (x, y), (bx, by)) > 0.0)
                && (orient((ax, ay), (bx, by), c) > 0.0) != (op > 0.0)
            {
                inside = !inside;
            }
        }
        inside
    }

    /// The side of `p`, on an edge of outline cell `k`, by the half-open rule: that of
    /// `p* = p + (δ, η)`, `0 < η ≪ δ` infinitesimal (a ray from `p*` to +x meets the edges the
    /// rule counts for `p`: module docs), from the side of `c` (the cell's centre or spot) and
    /// the cell's edges the segment from `c` to `p*` crosses. The cell's edges only, where
    /// the row's rule read every edge of the row (a comb's row has two a tooth, and the maximal
    /// pass tries spots along the outline's edges).
    #[cfg_attr(pt_size, optimize(size))]
    fn on_edge(&self, k: usize, c: (f64, f64), mut inside: bool, p: (f64, f64)) -> bool {
        let (a, b) = (self.cell_start[k] as usize, self.cell_start[k + 1] as usize);
        for &e in &self.cell_edges[a..b] {
            let [ax, ay, bx, by] = self.edges[e as usize];
            let (u, v) = ((ax, ay), (bx, by));
            // orient(c, p*, u) is orient(u, c, p*).
            if (orient_star(u, c, p) > 0.0) != (orient_star(v, c, p) > 0.0)
                && (orient(u, v, c) > 0.0) != (orient_star(u, v, p) > 0.0)
            {
                inside = !inside;
            }
        }
        inside
    }

    /// The edges of row `j`, by index.
    fn row(&self, j: usize) -> impl Iterator<Item = usize> + '_ {
        let (a, b) = (self.row_start[j] as usize, self.row_start[j + 1] as usize);
        self.row_edges[a..b].iter().map(|&e| e as usize)
    }

    /// The even-odd rule at `(x, y)` over row `j`'s edges (module docs), those `keep` names.
    fn crossings(&self, j: usize, x: f64, y: f64, keep: impl Fn(usize) -> bool) -> bool {
        let mut inside = false;
        #[cfg(test)]
        tests::ROW_READS.with(|n| n.set(n.get() + 1));
        for e in self.row(j).filter(|&e| keep(e)) {
            let [ax, ay, bx, by] = self.edges[e];
            if (ay > y) != (by > y) && x < ax + (bx - ax) * (y - ay) / (by - ay) {
                inside = !inside;
            }
        }
        inside
    }

    /// The table of polygons (module docs): checked, edges listed by row, outline cells marked,
    /// the others classified by their centre, then the pieces.
    #[cfg_attr(pt_size, optimize(size))]
    fn polygons(polygons: &[Vec<Vec<[f64; 2]>>], w: f64, h: f64, r: f64) -> Result<Region, Error> {
        let mut count = 0usize;
        let mut ring_no = 0u32;
        let mut perimeter = 0.0;
        // The rings' bounding box.
        let mut bounds = [f64::INFINITY, f64::INFINITY, 0.0f64, 0.0f64];
        for rings in polygons {
            for ring in rings {
                let ring = trimmed(ring);
                for (v, &[x, y]) in ring.iter().enumerate() {
                    if !(x.is_finite()
                        && y.is_finite()
                        && (0.0..=w).contains(&x)
                        && (0.0..=h).contains(&y))
                    {
                        return Err(Error::PolygonVertex(ring_no, v as u32));
                    }
                    bounds = [
                        bounds[0].min(x),
                        bounds[1].min(y),
                        bounds[2].max(x),
                        bounds[3].max(y),
                    ];
                }
                let distinct = ring
                    .iter()
                    .enumerate()
                    .filter(|&(v, p)| v == 0 || *p != ring[v - 1])
                    .count();
                if distinct < 3 {
                    return Err(Error::PolygonRing(ring_no));
                }
                if collinear(ring) {
                    return Err(Error::PolygonArea(ring_no));
                }
                count += ring.len();
                for v in 0..ring.len() {
                    let (p, q) = (ring[v], ring[(v + 1) % ring.len()]);
                    perimeter += math_hypot(q[0] - p[0], q[1] - p[1]);
                }
                ring_no += 1;
            }
        }
        if ring_no == 0 {
            return Err(Error::PolygonRing(0));
        }
        // Cells of about r (the sampler's own scale), finer where edges are short (few edges a
        // row), and at most MOST_CELLS; and an eighth of the shape or finer, however large r
        // (a count lays its shape out at the domain's spacing: a triangle of side 1 in 200²
        // was one cell of 86, where no piece was found, and a count of 1 did not fit).
        let mean_edge = perimeter / count as f64;
        let floor = crate::math::sqrt(w * h / MOST_CELLS as f64);
        let extent = (bounds[2] - bounds[0]).max(bounds[3] - bounds[1]);
        let side = (2.0 * mean_edge)
            .clamp((0.5 * r).min(0.125 * extent), r)
            .max(floor);
        let cols = ((w / side) as usize).clamp(1, MOST_CELLS);
        let rows = ((h / side) as usize).clamp(1, MOST_CELLS / cols);
        let mut g = Region::empty(w, h, cols, rows)?;
        let mut edges = room(count)?;
        // Each polygon's outer ring, as the range of its edges in `edges`.
        let mut outer = room(polygons.len())?;
        for rings in polygons {
            for (k, ring) in rings.iter().enumerate() {
                let ring = trimmed(ring);
                let first = edges.len();
                for v in 0..ring.len() {
                    let (p, q) = (ring[v], ring[(v + 1) % ring.len()]);
                    if p != q {
                        edges.push([p[0], p[1], q[0], q[1]]);
                    }
                }
                if k == 0 {
                    outer.push(first..edges.len());
                }
            }
        }
        g.edges = edges;
        g.index_rows()?;
        g.holes_inside(polygons, &outer)?;
        g.index_cells(true)?;
        g.classify();
        g.pieces()?;
        let mut boxes = room(outer.len())?;
        for ring in outer {
            let mut b = [f64::MAX, f64::MAX, f64::MIN, f64::MIN];
            for &[ax, ay, ..] in &g.edges[ring.clone()] {
                b = [b[0].min(ax), b[1].min(ay), b[2].max(ax), b[3].max(ay)];
            }
            boxes.push((ring, b));
        }
        g.outer = boxes;
        Ok(g)
    }

    /// Every hole lies inside its polygon's outer ring: each of its vertices is inside that
    /// ring by the even-odd rule, or on it. A vertex is tested against the edges of its row
    /// alone (`index_rows`), the outer ring's among them: testing it against the whole ring
    /// made two rings of n vertices n² tests.
    #[cfg_attr(pt_size, optimize(size))]
    fn holes_inside(
        &self,
        polygons: &[Vec<Vec<[f64; 2]>>],
        outer: &[core::ops::Range<usize>],
    ) -> Result<(), Error> {
        let mut ring_no = 0u32;
        for (rings, outer) in polygons.iter().zip(outer) {
            for (k, ring) in rings.iter().enumerate() {
                if k > 0
                    && trimmed(ring).iter().any(|&[x, y]| {
                        let j = self.cell(x, y).1;
                        let of_outer = |e: usize| outer.contains(&e);
                        let on = self.row(j).filter(|&e| of_outer(e)).any(|e| {
                            let [ax, ay, bx, by] = self.edges[e];
                            on_edge([ax, ay], [bx, by], [x, y])
                        });
                        !on && !self.crossings(j, x, y, of_outer)
                    })
                {
                    return Err(Error::PolygonHole(ring_no));
                }
                ring_no += 1;
            }
        }
        Ok(())
    }

    /// A mask over the domain `w × h` sampled at radii up to `r_max`: its pixels the cells, the
    /// outline between inside and outside pixels its edges (for the maximal pass), then the
    /// pieces and the deep cells. Its bytes borrowed: the wasm binding's, which JS wrote, are
    /// laid out where they are (a copy would raise wasm memory's high-water mark by their size
    /// for good).
    #[cfg_attr(pt_size, optimize(size))]
    pub(crate) fn mask(
        cols: usize,
        rows: usize,
        data: &[u8],
        threshold: u8,
        (w, h): (f64, f64),
        r_max: f64,
    ) -> Result<Region, Error> {
        if cols == 0 || rows == 0 || cols.checked_mul(rows) != Some(data.len()) {
            return Err(Error::Mask(data.len() as u32));
        }
        let threshold = threshold.max(1);
        let mut g = Region::empty(w, h, cols, rows)?;
        let mut n = 0usize;
        for (s, &v) in g.state.iter_mut().zip(data) {
            if v >= threshold {
                *s = IN;
                n += 1;
            }
        }
        if n == 0 {
            return Err(Error::MaskEmpty);
        }
        // The outline: each side of an inside pixel that faces outside (or the domain's edge).
        let mut edges = Vec::new();
        let mut short = None;
        for j in 0..rows {
            for i in 0..cols {
                g.outward_sides(i, j, &mut |e| {
                    if short.is_none() && edges.try_reserve(1).is_ok() {
                        edges.push(e);
                    } else {
                        short.get_or_insert(64 * edges.capacity().max(1));
                    }
                });
            }
        }
        if let Some(bytes) = short {
            return Err(Error::OutOfMemory(bytes));
        }
        g.edges = edges;
        g.pieces()?;
        g.mark_deep(2.0 * r_max)?;
        Ok(g)
    }

    /// `f(side)` for each side of a mask's pixel `(i, j)`, if it is inside, that faces a pixel
    /// that is not (or the domain's edge): the mask's outline, for its layout and `edges_near`.
    fn outward_sides(&self, i: usize, j: usize, f: &mut dyn FnMut([f64; 4])) {
        let on = |i: usize, j: usize| {
            i < self.cols && j < self.rows && matches!(self.state[j * self.cols + i], IN | DEEP)
        };
        if !on(i, j) {
            return;
        }
        let (x0, y0) = (i as f64 / self.sx, j as f64 / self.sy);
        let (x1, y1) = ((i + 1) as f64 / self.sx, (j + 1) as f64 / self.sy);
        // `wrapping_sub`: the pixel before the first is `usize::MAX`, past every edge, so off.
        for (ni, nj, e) in [
            (i.wrapping_sub(1), j, [x0, y0, x0, y1]),
            (i + 1, j, [x1, y0, x1, y1]),
            (i, j.wrapping_sub(1), [x0, y0, x1, y0]),
            (i, j + 1, [x0, y1, x1, y1]),
        ] {
            if !on(ni, nj) {
                f(e);
            }
        }
    }

    /// `f(edge)` for each edge through a cell that meets the square of half-side `d` round
    /// `(x, y)` (an edge may come more than once).
    pub(crate) fn edges_near(&self, (x, y): (f64, f64), d: f64, mut f: impl FnMut([f64; 4])) {
        let col = |v: f64| ((v * self.sx).max(0.0) as usize).min(self.cols - 1);
        let row = |v: f64| ((v * self.sy).max(0.0) as usize).min(self.rows - 1);
        if self.cell_start.is_empty() {
            if self.fun.is_none() {
                // A mask: its outline read off the pixels.
                for j in row(y - d)..=row(y + d) {
                    for i in col(x - d)..=col(x + d) {
                        self.outward_sides(i, j, &mut f);
                    }
                }
            }
            return;
        }
        for j in row(y - d)..=row(y + d) {
            for i in col(x - d)..=col(x + d) {
                let k = j * self.cols + i;
                let (a, b) = (self.cell_start[k] as usize, self.cell_start[k + 1] as usize);
                for &e in &self.cell_edges[a..b] {
                    f(self.edges[e as usize]);
                }
            }
        }
    }

    /// Row lists of the edges: each edge in every row its y-range meets.
    #[cfg_attr(pt_size, optimize(size))]
    fn index_rows(&mut self) -> Result<(), Error> {
        let rows = self.rows;
        let span = |g: &Region, ay: f64, by: f64| {
            let lo = ay.min(by) * g.sy;
            let hi = ay.max(by) * g.sy;
            (
                (lo.max(0.0) as usize).min(rows - 1),
                (hi.max(0.0) as usize).min(rows - 1),
            )
        };
        let mut start = room(rows + 1)?;
        start.resize(rows + 1, 0u32);
        for &[_, ay, _, by] in &self.edges {
            let (a, b) = span(self, ay, by);
            for j in a..=b {
                start[j + 1] += 1;
            }
        }
        for j in 0..rows {
            start[j + 1] += start[j];
        }
        let mut list = room(start[rows] as usize)?;
        list.resize(start[rows] as usize, 0u32);
        let mut fill = start.clone();
        for (e, &[_, ay, _, by]) in self.edges.iter().enumerate() {
            let (a, b) = span(self, ay, by);
            for j in a..=b {
                list[fill[j] as usize] = e as u32;
                fill[j] += 1;
            }
        }
        self.row_start = start;
        self.row_edges = list;
        Ok(())
    }

    /// The cells each edge passes through (with a hair of margin against rounding), marked
    /// EDGE, and their edge lists.
    #[cfg_attr(pt_size, optimize(size))]
    fn index_cells(&mut self, mark: bool) -> Result<(), Error> {
        let n = self.cols * self.rows;
        let mut start = room(n + 1)?;
        start.resize(n + 1, 0u32);
        self.each_cell(&mut |k, _| start[k + 1] += 1);
        for k in 0..n {
            start[k + 1] += start[k];
        }
        let mut list = room(start[n] as usize)?;
        list.resize(start[n] as usize, 0u32);
        let mut fill = start.clone();
        self.each_cell(&mut |k, e| {
            list[fill[k] as usize] = e;
            fill[k] += 1;
        });
        for k in 0..n {
            if mark && start[k + 1] > start[k] {
                self.state[k] = EDGE;
            }
        }
        self.cell_start = start;
        self.cell_edges = list;
        Ok(())
    }

    /// `f(cell, edge)` for every cell each edge passes through, once each (the cells of an
    /// edge, row by row, are a run of columns).
    #[cfg_attr(pt_size, optimize(size))]
    fn each_cell(&self, f: &mut dyn FnMut(usize, u32)) {
        let (cols, rows) = (self.cols, self.rows);
        let margin = 1e-9;
        for k in 0..self.edges.len() {
            let [ax, ay, bx, by] = self.edges[k];
            let (y_lo, y_hi) = (ay.min(by), ay.max(by));
            let j0 = ((y_lo * self.sy - margin).max(0.0) as usize).min(rows - 1);
            let j1 = ((y_hi * self.sy + margin).max(0.0) as usize).min(rows - 1);
            for j in j0..=j1 {
                // The edge's x-range within row j's band.
                let (b0, b1) = (j as f64 / self.sy, (j + 1) as f64 / self.sy);
                let at = |y: f64| {
                    if by == ay {
                        ax
                    } else {
                        ax + (bx - ax) * ((y - ay) / (by - ay)).clamp(0.0, 1.0)
                    }
                };
                let (x0, x1) = if by == ay {
                    (ax.min(bx), ax.max(bx))
                } else {
                    let (p, q) = (at(b0.max(y_lo)), at(b1.min(y_hi)));
                    (p.min(q), p.max(q))
                };
                let i0 = ((x0 * self.sx - margin).max(0.0) as usize).min(cols - 1);
                let i1 = ((x1 * self.sx + margin).max(0.0) as usize).min(cols - 1);
                for i in i0..=i1 {
                    f(j * cols + i, k as u32);
                }
            }
        }
    }

    /// Every cell no edge passes through takes its centre's side: the even-odd rule at the
    /// centre, one sorted row of crossings at a time.
    #[cfg_attr(pt_size, optimize(size))]
    /// Where the line at height `y` (in row `j`) crosses the outline, sorted, into `xs`.
    fn crossings_along(&self, j: usize, y: f64, xs: &mut Vec<f64>) {
        xs.clear();
        let (a, b) = (self.row_start[j] as usize, self.row_start[j + 1] as usize);
        for &e in &self.row_edges[a..b] {
            let [ax, ay, bx, by] = self.edges[e as usize];
            if (ay > y) != (by > y) {
                xs.push(ax + (bx - ax) * (y - ay) / (by - ay));
            }
        }
        heapsort(xs);
    }

    fn classify(&mut self) {
        let mut xs: Vec<f64> = Vec::new();
        for j in 0..self.rows {
            let y = (j as f64 + 0.5) / self.sy;
            self.crossings_along(j, y, &mut xs);
            // Crossings strictly right of the centre: odd is inside.
            let mut k = 0;
            for i in 0..self.cols {
                let x = (i as f64 + 0.5) / self.sx;
                while k < xs.len() && xs[k] <= x {
                    k += 1;
                }
                let odd = (xs.len() - k) % 2 == 1;
                let cell = j * self.cols + i;
                self.state[cell] = if self.state[cell] != EDGE {
                    if odd { IN } else { OUT }
                } else if self.near_centre(cell, (x, y)) {
                    self.alternate(i, j)
                } else if odd {
                    EDGE_IN
                } else {
                    EDGE_OUT
                };
            }
        }
    }

    /// The point `(u, v)` of cell `(i, j)`, in fractions of its sides.
    fn at(&self, i: usize, j: usize, (u, v): (f64, f64)) -> (f64, f64) {
        ((i as f64 + u) / self.sx, (j as f64 + v) / self.sy)
    }

    /// An outline cell's state when an edge passes through its centre: the first of [`SPOTS`]
    /// clear of its edges and that spot's side by the row's rule, or `EDGE` if none is.
    #[cfg_attr(pt_size, optimize(size))]
    fn alternate(&self, i: usize, j: usize) -> u8 {
        for (k, &uv) in SPOTS.iter().enumerate() {
            let c = self.at(i, j, uv);
            if !self.near_centre(j * self.cols + i, c) {
                return ALT + 2 * k as u8 + u8::from(self.crossings(j, c.0, c.1, |_| true));
            }
        }
        EDGE
    }

    /// Whether one of the cell's edges passes within rounding of `c` (its centre, or a spot
    /// in it; where the side of `c` is not to be trusted).
    #[cfg_attr(pt_size, optimize(size))]
    fn near_centre(&self, cell: usize, c: (f64, f64)) -> bool {
        let (a, b) = (
            self.cell_start[cell] as usize,
            self.cell_start[cell + 1] as usize,
        );
        let size = 1.0 / self.sx + 1.0 / self.sy;
        self.cell_edges[a..b].iter().any(|&e| {
            let [ax, ay, bx, by] = self.edges[e as usize];
            let len = (bx - ax).abs() + (by - ay).abs();
            orient((ax, ay), (bx, by), c).abs() <= 1e-9 * len * size
        })
    }

    /// The pieces: cells not outside, 4-connected. Each row's runs of such cells, joined to
    /// the runs they touch in the row above (union-find), then numbered in scan order.
    #[cfg_attr(pt_size, optimize(size))]
    fn pieces(&mut self) -> Result<(), Error> {
        let (cols, rows) = (self.cols, self.rows);
        let mut run_start = room(rows + 1)?;
        let mut runs: Vec<[u32; 4]> = Vec::new();
        // The union-find's parents, one a run.
        let mut up: Vec<u32> = Vec::new();
        let root = |up: &mut Vec<u32>, mut a: u32| {
            while up[a as usize] != a {
                let b = up[up[a as usize] as usize];
                up[a as usize] = b;
                a = b;
            }
            a
        };
        run_start.push(0);
        for j in 0..rows {
            let row = &self.state[j * cols..(j + 1) * cols];
            let mut i = 0;
            while i < cols {
                if row[i] == OUT {
                    i += 1;
                    continue;
                }
                let first = i;
                while i < cols && row[i] != OUT {
                    i += 1;
                }
                let k = runs.len() as u32;
                runs.try_reserve(1).map_err(|_| Error::OutOfMemory(16))?;
                up.try_reserve(1).map_err(|_| Error::OutOfMemory(4))?;
                runs.push([first as u32, i as u32, 0, j as u32]);
                up.push(k);
                // The runs of the row above that share a column with this one.
                if j > 0 {
                    for a in run_start[j - 1]..run_start[j] {
                        let [a0, a1, ..] = runs[a as usize];
                        if (a0 as usize) < i && a1 as usize > first {
                            let (x, y) = (root(&mut up, a), root(&mut up, k));
                            up[x.max(y) as usize] = x.min(y);
                        }
                    }
                }
            }
            run_start.push(runs.len() as u32);
        }
        // Number the pieces in scan order (a root is its piece's first run), then list each's runs.
        let mut count = 0u32;
        let mut number = room(runs.len())?;
        for k in 0..runs.len() as u32 {
            let r = root(&mut up, k);
            let p = if r == k {
                count += 1;
                count - 1
            } else {
                number[r as usize]
            };
            number.push(p);
            runs[k as usize][2] = p;
        }
        let mut start = room(count as usize + 1)?;
        start.resize(count as usize + 1, 0u32);
        for r in &runs {
            start[r[2] as usize + 1] += 1;
        }
        for p in 0..count as usize {
            start[p + 1] += start[p];
        }
        let mut list = room(runs.len())?;
        list.resize(runs.len(), 0u32);
        let mut fill = start.clone();
        for (k, r) in runs.iter().enumerate() {
            list[fill[r[2] as usize] as usize] = k as u32;
            fill[r[2] as usize] += 1;
        }
        self.run_start = run_start;
        self.runs = runs;
        self.piece_start = start;
        self.piece_runs = list;
        Ok(())
    }

    /// How many pieces.
    pub(crate) fn pieces_len(&self) -> usize {
        self.piece_start.len().saturating_sub(1)
    }

    /// The piece holding the in-domain position `(x, y)` (`u32::MAX`: none).
    pub(crate) fn piece_of(&self, x: f64, y: f64) -> u32 {
        if self.run_start.is_empty() || !(x >= 0.0 && x < self.w && y >= 0.0 && y < self.h) {
            return u32::MAX;
        }
        let (i, j) = self.cell(x, y);
        let (a, b) = (self.run_start[j] as usize, self.run_start[j + 1] as usize);
        // A row's runs are in column order and apart: the last to start at or before `i`, by
        // bisection (a comb's row has a run a tooth, and every point asks).
        let row = &self.runs[a..b];
        let k = row.partition_point(|r| r[0] as usize <= i);
        match k.checked_sub(1).map(|k| row[k]) {
            Some(r) if i < r[1] as usize => r[2],
            _ => u32::MAX,
        }
    }

    /// A spot of piece `p`: a run of it chosen by `t` ∈ [0, 1), a height in the run's row by `v`;
    /// along that line, in a polygon, the stretch between two crossings of the outline that
    /// holds `u`'s place in the run (or the one after it), so that a sliver far thinner than a
    /// cell is found as surely as a wide piece; a spot in it by `u`. Inside the shape but for
    /// the line's stretch being outside (the caller tests); no allocation (a step calls it).
    pub(crate) fn spot(&self, p: usize, t: f64, (u, v): (f64, f64)) -> (f64, f64) {
        let (a, b) = (
            self.piece_start[p] as usize,
            self.piece_start[p + 1] as usize,
        );
        let [first, end, _, row] =
            self.runs[self.piece_runs[a + ((t * (b - a) as f64) as usize).min(b - a - 1)] as usize];
        let (x0, x1) = (f64::from(first) / self.sx, f64::from(end) / self.sx);
        // Every other try (by `v`) in a polygon: just off an edge through the run's cells, on
        // a side `t`'s parity picks (a sliver far thinner than a line's chance to meet it).
        if !self.row_start.is_empty() && v >= 0.5 {
            let k = row as usize * self.cols
                + first as usize
                + ((u * f64::from(end - first)) as usize).min((end - first - 1) as usize);
            let (ea, eb) = (self.cell_start[k] as usize, self.cell_start[k + 1] as usize);
            if eb > ea {
                let w = 2.0 * v - 1.0;
                let e = self.cell_edges[ea + ((w * (eb - ea) as f64) as usize).min(eb - ea - 1)];
                return self.off_edge(e as usize, t);
            }
        }
        let v = if self.row_start.is_empty() {
            v
        } else {
            2.0 * v
        };
        let y = crate::math::below((f64::from(row) + v) / self.sy, self.h);
        let mut x = x0 + u * (x1 - x0);
        if !self.row_start.is_empty() {
            // The crossings of the line at y nearest x on either side (or the run's ends).
            let (mut lo, mut hi) = (x0, x1);
            let (ra, rb) = (
                self.row_start[row as usize] as usize,
                self.row_start[row as usize + 1] as usize,
            );
            for &e in &self.row_edges[ra..rb] {
                let [ax, ay, bx, by] = self.edges[e as usize];
                if (ay > y) != (by > y) {
                    let c = ax + (bx - ax) * (y - ay) / (by - ay);
                    if c <= x && c > lo {
                        lo = c;
                    } else if c > x && c < hi {
                        hi = c;
                    }
                }
            }
            // The stretch holding x, if inside; else the one beside it is (crossings alternate).
            if !self.contains(0.5 * (lo + hi), y) {
                let (mut next, mut prev) = (x1, x0);
                for &e in &self.row_edges[ra..rb] {
                    let [ax, ay, bx, by] = self.edges[e as usize];
                    if (ay > y) != (by > y) {
                        let c = ax + (bx - ax) * (y - ay) / (by - ay);
                        if c > hi && c < next {
                            next = c;
                        } else if c < lo && c > prev {
                            prev = c;
                        }
                    }
                }
                (lo, hi) = if hi < x1 { (hi, next) } else { (prev, lo) };
            }
            x = lo + u * (hi - lo);
        }
        (crate::math::below(x.max(0.0), self.w), y)
    }

    /// A spot just off edge `e`, at the place along it and on the side that `t` picks (a
    /// millionth of a cell off it, so that a sliver far thinner than a cell is found).
    #[inline(never)]
    fn off_edge(&self, e: usize, t: f64) -> (f64, f64) {
        let [ax, ay, bx, by] = self.edges[e];
        let f = t * 1e6 - (t * 1e6) as u64 as f64;
        let len = crate::math::sqrt((bx - ax) * (bx - ax) + (by - ay) * (by - ay));
        let side = if (t * 2e6) as u64 % 2 == 0 {
            1e-7
        } else {
            -1e-7
        } / (self.sx.max(self.sy) * len);
        let (x, y) = (
            ax + f * (bx - ax) - side * (by - ay),
            ay + f * (by - ay) + side * (bx - ax),
        );
        (
            crate::math::below(x.clamp(0.0, self.w), self.w),
            crate::math::below(y.clamp(0.0, self.h), self.h),
        )
    }

    /// How many polygons (0 for a mask or a closure).
    pub(crate) fn polygons_len(&self) -> usize {
        self.outer.len()
    }

    /// A spot of polygon `q` for its second chance (src/driver.rs `seed_polygon`): just off an
    /// edge of its outer ring chosen by `u` (for `v < 0.5`), or anywhere in that ring's bounding
    /// box by `t` and `u`. Not always inside (the caller tests).
    #[cfg_attr(pt_size, optimize(size))]
    pub(crate) fn polygon_spot(&self, q: usize, t: f64, (u, v): (f64, f64)) -> (f64, f64) {
        let (ring, [x0, y0, x1, y1]) = &self.outer[q];
        if v < 0.5 {
            let n = ring.len();
            return self.off_edge(ring.start + ((u * n as f64) as usize).min(n - 1), t);
        }
        (
            crate::math::below(x0 + t * (x1 - x0), self.w),
            crate::math::below(y0 + u * (y1 - y0), self.h),
        )
    }
}

/// For a row of cells: the columns with a cell not inside within `m` columns of them (a DEEP
/// cell counts as inside: `mark_deep` marks the rows above as it goes) get `by` added to their
/// count in `near` (1, or `u32::MAX` to take 1 away); `row` is room for the row's flags.
#[inline(never)]
fn near_row(cells: &[u8], m: usize, row: &mut [bool], near: &mut [u32], by: u32) {
    // The last cell not inside at or before i, then the first at or after it.
    let mut last = usize::MAX;
    for (i, &c) in cells.iter().enumerate() {
        if !matches!(c, IN | DEEP) {
            last = i;
        }
        row[i] = last != usize::MAX && i - last <= m;
    }
    let mut next = usize::MAX;
    for i in (0..cells.len()).rev() {
        if !matches!(cells[i], IN | DEEP) {
            next = i;
        }
        if row[i] || (next != usize::MAX && next - i <= m) {
            near[i] = near[i].wrapping_add(by);
        }
    }
}

/// Sort in place, in O(n log n) whatever the order (an insertion sort is quadratic on a comb
/// wound right to left: docs/history.md; the library's sort is kilobytes of `.wasm`).
fn heapsort(v: &mut [f64]) {
    fn sift(v: &mut [f64], mut root: usize, end: usize) {
        loop {
            let mut child = 2 * root + 1;
            if child >= end {
                return;
            }
            if child + 1 < end && v[child] < v[child + 1] {
                child += 1;
            }
            if v[root] >= v[child] {
                return;
            }
            v.swap(root, child);
            root = child;
        }
    }
    let n = v.len();
    for i in (0..n / 2).rev() {
        sift(v, i, n);
    }
    for end in (1..n).rev() {
        v.swap(0, end);
        sift(v, 0, end);
    }
}

/// A ring without its closing vertex (GeoJSON repeats the first at the end).
fn trimmed(ring: &[[f64; 2]]) -> &[[f64; 2]] {
    match ring {
        [first, .., last] if ring.len() > 1 && first == last => &ring[..ring.len() - 1],
        _ => ring,
    }
}

/// Twice the signed area of the triangle `a, b, c`: > 0 when `c` is left of `a → b`.
#[inline(always)]
fn orient((ax, ay): (f64, f64), (bx, by): (f64, f64), (cx, cy): (f64, f64)) -> f64 {
    (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
}

/// `orient(a, b, p*)`'s sign for `p* = p + (δ, η)`, `0 < η ≪ δ` infinitesimal: `orient(a, b, p)`
/// where it is not 0, else its derivative along x, else along y (0 only where `a = b`).
fn orient_star(a: (f64, f64), b: (f64, f64), p: (f64, f64)) -> f64 {
    let o = orient(a, b, p);
    if o != 0.0 {
        o
    } else if a.1 != b.1 {
        a.1 - b.1
    } else {
        b.0 - a.0
    }
}

/// Whether every vertex lies on one line (the ring encloses no area, whatever its winding).
fn collinear(ring: &[[f64; 2]]) -> bool {
    let a = (ring[0][0], ring[0][1]);
    let Some(b) = ring.iter().find(|p| (p[0], p[1]) != a) else {
        return true;
    };
    let b = (b[0], b[1]);
    ring.iter().all(|p| orient(a, b, (p[0], p[1])) == 0.0)
}

/// Whether `p` lies on the edge `a → b` (within rounding).
fn on_edge([ax, ay]: [f64; 2], [bx, by]: [f64; 2], [x, y]: [f64; 2]) -> bool {
    let cross = (bx - ax) * (y - ay) - (by - ay) * (x - ax);
    let scale = (bx - ax).abs() + (by - ay).abs();
    cross.abs() <= 1e-12 * scale * scale
        && x >= ax.min(bx)
        && x <= ax.max(bx)
        && y >= ay.min(by)
        && y <= ay.max(by)
}

fn math_hypot(x: f64, y: f64) -> f64 {
    crate::math::sqrt(x * x + y * y)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `mark_deep` against the rule read by brute force: a cell is DEEP when every cell of its
    /// square of `m` each way, inside the table, is inside (on tables with outlines and holes of
    /// every size, and a reach of 1 to 4 cells).
    #[test]
    fn deep_cells_are_those_whose_whole_square_is_inside() {
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        for case in 0..200 {
            let (cols, rows) = (5 + (next() % 40) as usize, 5 + (next() % 40) as usize);
            let mut g = Region::empty(cols as f64, rows as f64, cols, rows).unwrap();
            let holes = next() % 30;
            g.state.fill(IN);
            for k in 0..holes {
                let (i, j) = (
                    (next() % cols as u64) as usize,
                    (next() % rows as u64) as usize,
                );
                g.state[j * cols + i] = [OUT, EDGE, EDGE_IN, EDGE_OUT][(k % 4) as usize];
            }
            let before = g.state.clone();
            let reach = 0.5 + (next() % 4) as f64;
            g.mark_deep(reach).unwrap();
            let m = crate::math::ceil(reach) as usize + 1;
            for j in 0..rows {
                for i in 0..cols {
                    let fits =
                        2 * m < cols.min(rows) && i >= m && i + m < cols && j >= m && j + m < rows;
                    let deep = fits
                        && (j - m..=j + m)
                            .all(|b| (i - m..=i + m).all(|a| before[b * cols + a] == IN));
                    let want = if deep { DEEP } else { before[j * cols + i] };
                    assert_eq!(
                        g.state[j * cols + i],
                        want,
                        "case {case}: {cols} x {rows}, m {m}, cell ({i}, {j})"
                    );
                }
            }
        }
    }

    std::thread_local! {
        /// How many times this thread's tables read a whole row of edges (`crossings`).
        pub(super) static ROW_READS: core::cell::Cell<usize> = const { core::cell::Cell::new(0) };
    }

    /// A comb of `teeth` teeth, `[x0 + 2t, x0 + 2t + 1] × [5, 25]` on a spine `[0, w) × [0, 5]`.
    fn comb(teeth: usize, x0: f64) -> Vec<Vec<[f64; 2]>> {
        let w = 2.0 * teeth as f64 + 2.0 * x0;
        let mut ring = vec![[0.0, 0.0], [w, 0.0], [w, 5.0]];
        for t in (0..teeth).rev() {
            let x = x0 + 2.0 * t as f64;
            ring.extend([[x + 1.0, 5.0], [x + 1.0, 25.0], [x, 25.0], [x, 5.0]]);
        }
        ring.push([0.0, 5.0]);
        vec![ring]
    }

    /// A point exactly on an edge, or at a vertex, is decided in its cell as the row's rule
    /// decides it (the half-open rule: the point just right of it, and just above that), on
    /// axis-aligned and slanted edges, in cells whose centre an edge passes through and in
    /// others. (Was: the row's rule itself, every edge of the row, for each such point.)
    #[test]
    fn a_point_on_an_edge_is_decided_in_its_cell_as_the_rows_rule_decides() {
        let slanted = vec![
            vec![[1.0, 1.0], [9.0, 3.0], [5.0, 9.0], [3.0, 5.0]],
            vec![[4.0, 4.0], [6.0, 4.0], [5.0, 6.0]],
        ];
        let shapes = [(comb(40, 0.5), 81.0, 26.0, 1.0), (slanted, 10.0, 10.0, 0.5)];
        for (rings, w, h, r) in shapes {
            let g = Region::polygons(core::slice::from_ref(&rings), w, h, r).unwrap();
            let mut tried = 0;
            for ring in &rings {
                for v in 0..ring.len() {
                    let (a, b) = (ring[v], ring[(v + 1) % ring.len()]);
                    // Dyadic steps along the edge: exactly on it wherever they are representable.
                    for t in 0..=16 {
                        let f = f64::from(t) / 16.0;
                        let p = (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]));
                        if !(p.0 >= 0.0 && p.0 < w && p.1 >= 0.0 && p.1 < h) {
                            continue;
                        }
                        let (_, j) = g.cell(p.0, p.1);
                        let want = g.crossings(j, p.0, p.1, |_| true);
                        assert_eq!(g.contains(p.0, p.1), want, "{p:?} on ({a:?}, {b:?})");
                        tried += 1;
                    }
                }
            }
            assert!(tried > 100, "{tried} points on the edges");
        }
    }

    /// A comb whose cells' centres lie on its teeth's edges: no candidate reads the row's
    /// edges, on an edge or off it (was: such cells, and every point on an edge, read the
    /// whole row, two edges a tooth, so a comb's fill was quadratic in its teeth: docs/
    /// history.md). And a point's piece is the one a scan of the row's runs finds (bisected now).
    #[test]
    fn a_comb_is_decided_cell_by_cell_and_its_pieces_by_bisection() {
        let teeth = 400;
        let g = Region::polygons(&[comb(teeth, 0.5)], 2.0 * teeth as f64 + 1.0, 26.0, 1.0).unwrap();
        // Cells of 1 × 1: the teeth's edges at x + 0.5 pass through the centres.
        assert_eq!((g.sx, g.sy), (1.0, 1.0));
        assert!(
            g.state.iter().any(|&c| c >= ALT),
            "no cell with an edge through its centre"
        );
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut unit = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let before = ROW_READS.with(|n| n.get());
        let (w, h) = (g.w, g.h);
        for _ in 0..20_000 {
            g.contains(unit() * w, unit() * h);
            // On a tooth's side, and on a cell's centre line through it.
            let t = (unit() * teeth as f64) as usize;
            let x = 0.5 + 2.0 * t as f64 + if unit() < 0.5 { 0.0 } else { 1.0 };
            g.contains(x, 5.0 + unit() * 20.0);
            g.contains(x, (5.0 + (unit() * 20.0) as usize as f64) + 0.5);
        }
        assert_eq!(ROW_READS.with(|n| n.get()) - before, 0, "row reads");
        for j in 0..g.rows {
            let row = &g.runs[g.run_start[j] as usize..g.run_start[j + 1] as usize];
            for i in 0..g.cols {
                let (x, y) = g.at(i, j, (0.5, 0.5));
                let scan = row
                    .iter()
                    .find(|r| (r[0] as usize) <= i && i < r[1] as usize)
                    .map_or(u32::MAX, |r| r[2]);
                assert_eq!(g.piece_of(x, y), scan, "cell ({i}, {j})");
            }
        }
    }
}

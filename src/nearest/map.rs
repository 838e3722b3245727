//! The nearest-point map: for each pixel centre of a raster over the domain, the index of the
//! nearest point (a Voronoi map), a tile at a time, in work that does not grow with the empty
//! space a query would search.
//!
//! ```text
//!   pixel (i, j) of a cols × rows raster:  centre ((i + ½)·W/cols, (j + ½)·H/rows)
//!   a site:            a point, or on a torus one of its images shifted by whole periods
//!   a tile's sites:    those nearer than s₀ to some spot of the box of its pixel centres,
//!                      s₀ the site nearest the box's centre:
//!                      min over the box of d²(p, q) − d²(p, s₀) ≤ 0, at the box's corner
//!                      farthest along q − s₀ (the difference is linear in p)
//! ```
//!
//! A pixel's nearest site passes its tile's test (at the pixel, it is nearer than `s₀`), so
//! each part of the tile tests only its parent's sites: a tile with one site left is filled at
//! once, one with more is cut in two, and a single pixel takes the nearest of its own by the
//! one tie rule (the lower index). A tile's first sites are the points (on a torus, with
//! their images a period away) within `d(c, s₀) + 2h` of the box's centre `c`, `h` its half
//! diagonal: the triangle inequality's bound on any pixel's nearest.
//!
//! Where the set is dense round a tile (the usual map), a query of rings of cells a pixel
//! (src/nearest.rs) reads a few cells and is cheaper than any cut: so a tile is first mapped
//! that way, and cut only once its queries read more than [`QUERY_CELLS`] a pixel. There the
//! set is sparse somewhere, and a query would read every empty cell out to its pixel's nearest
//! point, or every point past a bound: thousands of reads a pixel for a few thousand points
//! over a large grid (docs/performance.md, Nearest map).

use alloc::vec::Vec;

use super::{Cells, nearest, nearest_within};
use crate::domain::Domain;
use crate::error::Error;
use crate::points::Points;

#[cfg(test)]
std::thread_local! {
    /// Sites tested on this thread: the work tests' count.
    static TESTS: core::cell::Cell<u64> = const { core::cell::Cell::new(0) };
}

/// A tile of a `cols × rows` raster over the domain: `w × h` pixels from `(i0, j0)`.
#[derive(Debug, Clone, Copy)]
#[doc(hidden)]
pub struct Tile {
    pub cols: u32,
    pub rows: u32,
    pub i0: u32,
    pub j0: u32,
    pub w: u32,
    pub h: u32,
}

/// The cells a tile's queries may read, a pixel, before it is cut instead: a query in a
/// saturated set reads about 15 cells and points (the work test below).
const QUERY_CELLS: usize = 32;

/// A tile of at most `most` pixels of a `cols × rows` raster over `width × height`, about
/// square in the domain (its sites are those within its diagonal, so a thin tile holds many).
pub(crate) fn tile_shape(cols: u32, rows: u32, width: f64, height: f64, most: u32) -> (u32, u32) {
    // Pixel height over width; the tile's rows are the square root of `most` over it.
    let aspect = (height / f64::from(rows)) / (width / f64::from(cols));
    // At most `most` rows, so that a raster one pixel wide still has tiles of at most `most`
    // pixels (it had one of `rows`, and JS a width of 0 and a loop without end).
    let th = (crate::math::sqrt(f64::from(most) / aspect) as u32).clamp(1, rows.min(most).max(1));
    (cols.clamp(1, (most / th).max(1)), th)
}

/// A point, or an image of it on a torus: where, and which point.
#[derive(Clone, Copy)]
struct Site {
    x: f64,
    y: f64,
    index: u32,
}

impl Site {
    #[inline]
    fn d2(self, x: f64, y: f64) -> f64 {
        #[cfg(test)]
        TESTS.with(|t| t.set(t.get() + 1));
        let (dx, dy) = (self.x - x, self.y - y);
        dx * dx + dy * dy
    }

    /// Nearer `(x, y)` than `other` by the tie rule (the lower index at the same distance).
    #[inline]
    fn beats(self, d: f64, other: (f64, u32)) -> bool {
        d < other.0 || (d == other.0 && self.index < other.1)
    }
}

/// A box of pixel centres: its corners, in the domain's units.
#[derive(Clone, Copy)]
struct Bounds {
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
}

/// What every part of a tile reads: the grid and the points (for the queries), the pixels'
/// size, and the tile's own output, rows `stride` apart.
struct Map<'a, G> {
    grid: &'a G,
    points: &'a Points,
    domain: &'a Domain,
    sx: f64,
    sy: f64,
    out: &'a mut [u32],
    stride: usize,
    origin: (u32, u32),
}

impl<G: Cells> Map<'_, G> {
    /// The box of the pixel centres of `[i0, i0 + w) × [j0, j0 + h)`.
    fn bounds(&self, (i0, j0, w, h): (u32, u32, u32, u32)) -> Bounds {
        let at = |i: u32, s: f64| (f64::from(i) + 0.5) * s;
        Bounds {
            x0: at(i0, self.sx),
            y0: at(j0, self.sy),
            x1: at(i0 + w - 1, self.sx),
            y1: at(j0 + h - 1, self.sy),
        }
    }

    fn fill(&mut self, (i0, j0, w, h): (u32, u32, u32, u32), q: u32) {
        for j in j0..j0 + h {
            let row = (j - self.origin.1) as usize * self.stride;
            let from = row + (i0 - self.origin.0) as usize;
            self.out[from..from + w as usize].fill(q);
        }
    }

    /// Each pixel of the part by the one query, while the queries read on the whole at most
    /// [`QUERY_CELLS`] cells a pixel, or as many as cutting would measure (`cut`, its two
    /// passes over the sites), and a start: whether they finished.
    #[cfg_attr(pt_size, optimize(size))]
    fn pixels(&mut self, (i0, j0, w, h): (u32, u32, u32, u32), cut: usize) -> bool {
        let a_pixel = QUERY_CELLS.max(cut / (w * h) as usize);
        let mut limit = 8 * a_pixel;
        for j in j0..j0 + h {
            for i in i0..i0 + w {
                let (x, y) = (
                    (f64::from(i) + 0.5) * self.sx,
                    (f64::from(j) + 0.5) * self.sy,
                );
                limit = limit.saturating_add(a_pixel);
                let q = nearest_within(self.grid, self.points, self.domain, x, y, &mut limit);
                if limit == 0 {
                    return false;
                }
                self.fill((i, j, 1, 1), q.unwrap_or(crate::NO_PARENT));
            }
        }
        true
    }

    /// Map the part `(i0, j0, w, h)` from the sites `list[start..]` (which hold each of its
    /// pixels' nearest); `list` grows by the part's own and is cut back after.
    #[cfg_attr(pt_size, optimize(size))]
    fn part(
        &mut self,
        list: &mut Vec<Site>,
        start: usize,
        part: (u32, u32, u32, u32),
    ) -> Result<(), Error> {
        let b = self.bounds(part);
        let (cx, cy) = ((b.x0 + b.x1) / 2.0, (b.y0 + b.y1) / 2.0);
        let end = list.len();
        let mut best = (f64::INFINITY, u32::MAX);
        // Never empty (the tile's first sites hold the nearest of its centre), but no trap if so.
        let Some(&mut mut near) = list.get_mut(start) else {
            self.fill(part, crate::NO_PARENT);
            return Ok(());
        };
        for &q in &list[start..end] {
            let d = q.d2(cx, cy);
            if q.beats(d, best) {
                (best, near) = ((d, q.index), q);
            }
        }
        let (_, _, w, h) = part;
        if end - start == 1 {
            self.fill(part, best.1);
            return Ok(());
        }
        if w == 1 && h == 1 {
            // A pixel (whose centre is the box's): its nearest site, unless another is as near
            // within rounding; then the one query's answer, whose arithmetic (the shortest way
            // round, not a shifted image) decides a tie on a torus.
            let tie = list[start..end]
                .iter()
                .any(|q| q.index != best.1 && q.d2(cx, cy) <= best.0 * (1.0 + 1e-9));
            let q = if tie {
                nearest(self.grid, self.points, self.domain, cx, cy).unwrap_or(best.1)
            } else {
                best.1
            };
            self.fill(part, q);
            return Ok(());
        }
        list.try_reserve(end - start)
            .map_err(|_| Error::OutOfMemory(size_of::<Site>() * (end - start)))?;
        let mut one = true;
        for k in start..end {
            let q = list[k];
            // The corner farthest along q − s₀, where q gains most on s₀; a little slack, so
            // rounding never drops a site that can win (an extra one costs a test).
            let x = if q.x > near.x { b.x1 } else { b.x0 };
            let y = if q.y > near.y { b.y1 } else { b.y0 };
            let (dq, dn) = (q.d2(x, y), near.d2(x, y));
            if dq - dn <= 1e-9 * (dq + dn) {
                one &= q.index == near.index;
                list.push(q);
            }
        }
        if one {
            self.fill(part, near.index);
        } else if f64::from(w) * self.sx >= f64::from(h) * self.sy && w > 1 || h == 1 {
            self.part(list, end, (part.0, part.1, w / 2, h))?;
            self.part(list, end, (part.0 + w / 2, part.1, w - w / 2, h))?;
        } else {
            self.part(list, end, (part.0, part.1, w, h / 2))?;
            self.part(list, end, (part.0, part.1 + h / 2, w, h - h / 2))?;
        }
        list.truncate(end);
        Ok(())
    }
}

/// Map `tile` into `out`, whose first entry is the tile's first pixel and whose rows are
/// `stride` apart ([`crate::NO_PARENT`] everywhere when there are no points). Allocates only
/// its list of sites, fallibly.
#[cfg_attr(pt_size, optimize(size))]
pub(crate) fn tile(
    grid: &impl Cells,
    points: &Points,
    domain: &Domain,
    tile: Tile,
    out: &mut [u32],
    stride: usize,
) -> Result<(), Error> {
    let (w, h) = (domain.width, domain.height);
    let mut map = Map {
        grid,
        points,
        domain,
        sx: w / f64::from(tile.cols),
        sy: h / f64::from(tile.rows),
        out,
        stride,
        origin: (tile.i0, tile.j0),
    };
    let part = (tile.i0, tile.j0, tile.w, tile.h);
    // Each point, and on a torus its images a period away (the shortest way round from a pixel
    // is to one of them): the sites a cut reads.
    // First a query a pixel, as long as they read a few cells a pixel (a set dense round the
    // tile, the usual map), or no more than cutting would: cheaper than any cut. Past that, the
    // tile is sparse somewhere and its queries would read the empty space: cut it instead.
    let images: &[f64] = if domain.torus() {
        &[0.0, -1.0, 1.0]
    } else {
        &[0.0]
    };
    if map.pixels(part, 2 * images.len() * images.len() * points.len()) {
        return Ok(());
    }
    if points.len() == 0 {
        map.fill(part, crate::NO_PARENT);
        return Ok(());
    }
    // Every site, in two passes: the nearest to the centre, then those within the bound it
    // gives, so the list holds no site that cannot be nearest.
    let b = map.bounds(part);
    let (cx, cy) = ((b.x0 + b.x1) / 2.0, (b.y0 + b.y1) / 2.0);
    let half = crate::math::sqrt((b.x1 - cx) * (b.x1 - cx) + (b.y1 - cy) * (b.y1 - cy));
    let mut list: Vec<Site> = Vec::new();
    let mut bound = f64::INFINITY;
    for pass in 0..2 {
        for q in 0..points.len() as u32 {
            let (px, py) = points.xy(q);
            for k in 0..images.len() * images.len() {
                let s = Site {
                    x: px + images[k % images.len()] * w,
                    y: py + images[k / images.len()] * h,
                    index: q,
                };
                let d = s.d2(cx, cy);
                if pass == 0 {
                    bound = bound.min(d);
                } else if d <= bound {
                    list.try_reserve(1)
                        .map_err(|_| Error::OutOfMemory(size_of::<Site>() * (list.len() + 1)))?;
                    list.push(s);
                }
            }
        }
        let reach = (crate::math::sqrt(bound) + 2.0 * half) * (1.0 + 1e-9);
        bound = reach * reach;
    }
    map.part(&mut list, 0, part)
}

#[cfg(test)]
mod tests {
    use super::TESTS;
    use crate::Options;

    /// The distances a map measures, a pixel.
    /// The sites a map tests and the cells and points its queries read, a pixel.
    fn per_pixel(s: &crate::Sampler, cols: u32, rows: u32) -> f64 {
        TESTS.with(|t| t.set(0));
        super::super::READS.with(|t| t.set(0));
        let map = s.nearest_map(cols, rows).unwrap();
        assert!(map.iter().all(|&k| (k as usize) < s.len()));
        let work = TESTS.with(|t| t.get()) + super::super::READS.with(|t| t.get());
        work as f64 / f64::from(cols * rows)
    }

    /// A tile holds at least one pixel and at most `most`, however thin the raster or its
    /// pixels (1 × 65,539 had a tile of 65,537 pixels, and JS's formula one 0 pixels wide).
    #[test]
    fn a_tile_is_one_pixel_to_most_whatever_the_raster() {
        for (cols, rows) in [
            (1, 65_539),
            (65_539, 1),
            (2, 131_073),
            (3, 70_000),
            (1, 1),
            (4096, 4096),
        ] {
            for (w, h) in [(100.0, 100.0), (1e-3, 1e3), (1e3, 1e-3)] {
                let (tw, th) = super::tile_shape(cols, rows, w, h, 1 << 16);
                assert!(
                    tw >= 1 && th >= 1 && tw <= cols && th <= rows,
                    "{cols} x {rows}: {tw} x {th}"
                );
                assert!(
                    u64::from(tw) * u64::from(th) <= 1 << 16,
                    "{cols} x {rows} over {w} x {h}: {tw} x {th}"
                );
            }
        }
    }

    /// Scattered points over a large grid, a cluster in a corner of one, and a saturated set:
    /// a few distances a pixel. The per-pixel search read every empty cell out to the nearest
    /// point, or every point past a bound: about 2,000 reads a pixel for 3,000 scattered points
    /// over 2000² at r = 1 (9.5 s for a 1024² map in wasm), 4,000 for a cluster of 3,000.
    #[test]
    fn a_map_measures_a_few_distances_a_pixel_however_sparse_the_set() {
        let o = Options::new(2000.0, 2000.0, 1.0).seed(3);
        let mut spread = o.build().unwrap();
        let mut state = 12345u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64 * 2000.0
        };
        while spread.len() < 3000 {
            let _ = spread.add_seed(next(), next(), 0);
        }
        let mut cluster = o.build().unwrap();
        cluster.add_seed(5.0, 5.0, 0).unwrap();
        cluster.step_points(2999);
        let mut full = Options::new(300.0, 200.0, 2.0).seed(1).build().unwrap();
        full.fill();
        let mut many = o.build().unwrap();
        while many.len() < 30_000 {
            let _ = many.add_seed(next(), next(), 0);
        }
        // A lattice 4 apart at r = 1 (a query reads a few dozen cells) on a torus (9 images).
        let mut lattice = Options::new(500.0, 500.0, 1.0).wrap(true).build().unwrap();
        for k in 0..125 * 125 {
            lattice
                .add_seed(
                    f64::from(k % 125) * 4.0 + 1.0,
                    f64::from(k / 125) * 4.0 + 1.0,
                    0,
                )
                .unwrap();
        }
        for (what, s, cols, rows) in [
            ("scattered", &spread, 1024, 1024),
            // Pixels 128 times as tall as wide: tiles square in pixels were thin in the domain,
            // and each held most of the points (7.7 s for 65536 × 256 in wasm).
            ("30,000 scattered, thin pixels", &many, 8192, 32),
            ("a lattice on a torus", &lattice, 512, 512),
            ("clustered", &cluster, 1024, 1024),
            (
                "saturated, pixels smaller than the spacing",
                &full,
                900,
                600,
            ),
            ("saturated, pixels larger", &full, 100, 60),
        ] {
            let work = per_pixel(s, cols, rows);
            assert!(work < 50.0, "{what}: {work} distances a pixel");
        }
    }
}

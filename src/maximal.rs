//! Maximal sets: after Bridson, a gap-filling pass so that every point of the domain lies within
//! `r` of a sample (no gap where another point would fit).
//!
//! Bridson stops when every active point has failed `k` times, which leaves a little of the
//! area uncovered, in small holes (docs/performance.md, Maximal sets). The pass finds them from the points, not from
//! the grid's cells. If some spot of the domain were farther than `r` from every point, the
//! boundary of the uncovered part would have a vertex: where two circles of radius `r` cross,
//! where a circle crosses the domain's edge, or a corner of the domain. Each of those is tried:
//!
//! ```text
//!        \  free  /       circles p and q cross at v; if no third disc holds v, the
//!         \   ↑  /        spot just off v along the chord's perpendicular (away from
//!      p   \  v /   q     the chord's midpoint) is outside both, and a seed goes there
//!           \  /
//!    edge ---x----x---    a circle crossing an edge: the spot off it into the domain
//! ```
//!
//! So the pass visits each point `p` once, in index order, and tries the vertices that belong to
//! it: the crossings of its circle with each earlier point's within `2r` (each pair once), and
//! with the domain's edges; then, once every point is visited, the four corners. A vertex inside
//! a third disc by more than the largest nudge is settled at once (most are); any other is tried
//! as a seed at each of [`NUDGES`] off it, through the exact test a seed gets (`add_point`'s),
//! so "maximal" is to within rounding (a sliver thinner than 1e-11 r may stay; the proof allows
//! 1e-9 r). Points only ever add cover, so a vertex settled stays settled. A seed (group 0, no
//! parent, like the automatic first one) is not made active: Bridson leaves slivers, where a
//! seed's `k` candidates almost never fit (at 1000², r = 2: 251 children from 18,218 seeds at
//! k = 30, 1,299 from 40,652 at k = 5), and they cost more than the pass's own visit. The seed
//! is a later point, visited in turn, and a gap left beside it gets a seed of its own. Every
//! point's vertices are tried once: the pass costs about what a point's neighbours cost to read,
//! about 10 of them.
//!
//! In a shape (src/shape.rs) the outline adds vertices of its own: where p's circle crosses an
//! edge of the outline (tried off it on both sides of the edge), and, once every point is
//! visited, the outline's own vertices (tried in eight directions and along each edge, turned a
//! hair to either side, so a sharp corner's inside is reached). A seed goes only inside the
//! shape, so with these the uncovered part of the inside, if any, has a vertex that is tried.
//!
//! The pass is part of the step: `Step::Swept` while a step's [`POINTS_A_STEP`] points gave no
//! gap, `Step::Done` once every point and the corners are settled. tests/native/maximal.rs proves the
//! result another way: every Delaunay triangle's circumradius is at most `r`, and every point
//! of the domain's border is within `r` of a sample.

use crate::domain::{Domain, shortest};
use crate::grid::{Grid, Near};
use crate::math;
use crate::points::Points;
use crate::step::Gap;

/// The most points one step's pass visits.
const POINTS_A_STEP: usize = 1024;
/// The most spots one step's pass tries by the exact test, give or take one point's: where a
/// shape's outline is dense (a ring of thousands of long, crossing edges), one point's circle
/// crosses hundreds of edges, and 1024 points' crossings took a step hundreds of milliseconds.
const SPOTS_A_STEP: usize = 1 << 14;
/// How far (× r) a vertex is moved into the free side to be tried: the first distance whose spot
/// is free wins, so a gap far thinner than the largest is found.
const NUDGES: [f64; 3] = [1e-5, 1e-8, 1e-11];

/// How deep (× r) in a disc the `f32` screen must find a vertex to call it settled: far more than
/// the largest nudge plus the screen's error (see `vertex_gap`); a vertex less deep is tried
/// exactly, which only costs time.
const DEEP: f64 = 2e-4;

/// How far (× r) a point placed from the gather's `f32` offsets can be from its true position:
/// a few `f32` ulps of offsets under 4 cells (about 1e-6 cells), with room to spare.
const SLOP: f64 = 1e-6;

/// Points r apart within 2r of a point number at most 24 (discs of radius r/2 in one of 2.5r):
/// at most 48 crossings with their circles and 8 with the edges.
const MOST_VERTICES: usize = 56;

/// A vertex to try, from the point visited, and the way off it.
type Vertex = ((f64, f64), (f64, f64));

/// The pass's state: the next point to visit, and whether the corners are settled.
#[derive(Debug, Clone, Default)]
pub(crate) struct Gaps {
    next: usize,
    corners: bool,
    /// The next outline edge whose ends are tried (a shape's).
    vertex: usize,
}

impl Gaps {
    /// Whether the pass is over for a set of `points` points.
    pub(crate) fn over(&self, points: usize) -> bool {
        self.next >= points && self.corners
    }

    pub(crate) fn clear(&mut self) {
        self.next = 0;
        self.corners = false;
        self.vertex = 0;
    }
}

/// The ways off an outline vertex `a` (of the edge `a → b`) a seed is tried: along the edge
/// turned a hair either way (into a sharp corner's inside), then the eight directions.
pub(crate) fn corner_ways((ax, ay): (f64, f64), (bx, by): (f64, f64)) -> [(f64, f64); 10] {
    let (dx, dy) = unit(bx - ax, by - ay);
    let (c, s) = (0.999_95, 0.01);
    let h = core::f64::consts::FRAC_1_SQRT_2;
    [
        (dx * c - dy * s, dy * c + dx * s),
        (dx * c + dy * s, dy * c - dx * s),
        (1.0, 0.0),
        (-1.0, 0.0),
        (0.0, 1.0),
        (0.0, -1.0),
        (h, h),
        (-h, h),
        (h, -h),
        (-h, -h),
    ]
}

/// `(x, y)` scaled to length 1 (or zero).
pub(crate) fn unit(x: f64, y: f64) -> (f64, f64) {
    let n = math::sqrt(x * x + y * y);
    if n > 0.0 { (x / n, y / n) } else { (0.0, 0.0) }
}

/// What the pass reads: the grid, the points and the domain, and the radius; and the spots it
/// has tried this step.
struct Pass<'a> {
    grid: &'a Grid,
    points: &'a Points,
    domain: &'a Domain,
    r: f64,
    spots: core::cell::Cell<usize>,
}

/// One step of the pass (module docs): a seed in the first gap found among the next
/// [`POINTS_A_STEP`] points' vertices, then the corners; `Swept` when there was none yet,
/// `Done` once every point and the corners are settled. The seed is the caller's to place
/// (not active).
#[inline(never)]
pub(crate) fn step(grid: &Grid, points: &Points, domain: &Domain, r: f64, gaps: &mut Gaps) -> Gap {
    let pass = Pass {
        grid,
        points,
        domain,
        r,
        spots: core::cell::Cell::new(0),
    };
    let seed = |(x, y)| Gap::Seed(((x, y), r), false);
    let end = gaps.next + POINTS_A_STEP;
    while gaps.next < points.len() && gaps.next < end && pass.spots.get() < SPOTS_A_STEP {
        let i = gaps.next;
        gaps.next += 1;
        if let Some(at) = pass.vertex_gap(i) {
            // The seed holds that vertex, not necessarily the point's others: visited again.
            gaps.next = i;
            return seed(at);
        }
    }
    if gaps.next < points.len() {
        return Gap::Swept;
    }
    // A torus has no corners (nor edges: `vertex_gap`).
    if !gaps.corners && !domain.torus() {
        let (w, h) = (domain.width, domain.height);
        let h2 = core::f64::consts::FRAC_1_SQRT_2;
        for (v, u) in [
            ((0.0, 0.0), (h2, h2)),
            ((w, 0.0), (-h2, h2)),
            ((0.0, h), (h2, -h2)),
            ((w, h), (-h2, -h2)),
        ] {
            if let Some(at) = pass.seed_off(v, u) {
                // Its points are visited, then the corners again.
                return seed(at);
            }
        }
    }
    gaps.corners = true;
    // A shape's outline vertices, the next POINTS_A_STEP edges' ends a step.
    if let Some(g) = domain.shape() {
        let end = (gaps.vertex + POINTS_A_STEP).min(g.edges.len());
        while gaps.vertex < end && pass.spots.get() < SPOTS_A_STEP {
            let [ax, ay, bx, by] = g.edges[gaps.vertex];
            if let Some(at) = pass
                .corner((ax, ay), (bx, by))
                .or_else(|| pass.corner((bx, by), (ax, ay)))
            {
                // The seed covers this vertex: its points are visited, then the rest.
                gaps.corners = false;
                return seed(at);
            }
            gaps.vertex += 1;
        }
        if gaps.vertex < g.edges.len() {
            gaps.corners = false;
            return Gap::Swept;
        }
    }
    Gap::Done
}

impl Pass<'_> {
    /// Where a seed goes just off vertex `v` along `u` (a unit vector): the first of
    /// [`NUDGES`] where the exact test (a seed's: in the domain, `r` from every point) takes
    /// it. On a torus the spot is brought into the domain first (a vertex of a point near a
    /// seam may lie across it).
    fn seed_off(&self, (vx, vy): (f64, f64), (ux, uy): (f64, f64)) -> Option<(f64, f64)> {
        let (r, domain) = (self.r, self.domain);
        let torus = domain.torus();
        let pos = &self.points.positions;
        self.spots.set(self.spots.get() + 1);
        #[cfg(all(test, feature = "std"))]
        tests::TRIED.with(|t| t.set(t.get() + 1));
        NUDGES.iter().find_map(|&e| {
            // A nudge within a few units in the last place of the coordinates (far from the
            // origin) moves the spot no farther than the vertex's own rounding: it would test
            // the vertex again, often exactly on an edge. The larger nudges were tried, and a
            // gap thinner than that is within rounding.
            if e * r < 8.0 * f64::EPSILON * vx.abs().max(vy.abs()) {
                return None;
            }
            let (x, y) = (vx + e * r * ux, vy + e * r * uy);
            let (x, y) = domain.wrapped(x, y, torus);
            // The grid's test first: it refuses nearly every spot, and costs less than a
            // shape's outline test (which reads the outline cell's edges).
            (self
                .grid
                .conflict_in(domain, x, y, r * r, pos, u32::MAX)
                .is_none()
                && domain.inside(x, y))
            .then_some((x, y))
        })
    }

    /// A seed just off the outline vertex `a` (of the edge `a → b`): in eight directions, and
    /// along the edge turned a hair either way (module docs).
    #[cfg_attr(pt_size, optimize(size))]
    fn corner(&self, a: (f64, f64), b: (f64, f64)) -> Option<(f64, f64)> {
        corner_ways(a, b)
            .into_iter()
            .find_map(|u| self.seed_off(a, u))
    }

    /// Where p's circle crosses the outline's edges near it, each crossing tried off it on both
    /// sides of the edge (which is inside is the seed test's to say): a seed in the first gap.
    #[cfg_attr(pt_size, optimize(size))]
    fn outline_gap(&self, (px, py): (f64, f64)) -> Option<(f64, f64)> {
        let g = self.domain.shape()?;
        let r = self.r;
        let mut found = None;
        g.edges_near((px, py), r, |[ax, ay, bx, by]| {
            if found.is_some() {
                return;
            }
            // |a + t (b - a) - p|² = r², t in [0, 1].
            let (ex, ey) = (bx - ax, by - ay);
            let (fx, fy) = (ax - px, ay - py);
            let (qa, qb, qc) = (
                ex * ex + ey * ey,
                2.0 * (fx * ex + fy * ey),
                fx * fx + fy * fy - r * r,
            );
            let disc = qb * qb - 4.0 * qa * qc;
            if qa == 0.0 || disc < 0.0 {
                return;
            }
            let root = math::sqrt(disc);
            let (nx, ny) = unit(-ey, ex);
            for t in [(-qb - root) / (2.0 * qa), (-qb + root) / (2.0 * qa)] {
                if (0.0..=1.0).contains(&t) {
                    let v = (fx + t * ex, fy + t * ey);
                    for side in [1.0, -1.0] {
                        let u = unit(v.0 / r + side * nx, v.1 / r + side * ny);
                        found = found.or_else(|| self.seed_off((px + v.0, py + v.1), u));
                    }
                }
            }
        });
        found
    }

    /// The vertices that belong to point `i` (module docs): a seed in the first that is a gap.
    fn vertex_gap(&self, i: usize) -> Option<(f64, f64)> {
        let (r, c) = (self.r, self.grid.cell_size());
        let (r2, (w, h)) = (r * r, (self.domain.width, self.domain.height));
        let (px, py) = self.points.xy(i as u32);
        // Every point within 2r of p (a disc that holds a vertex on p's circle is that near),
        // as offsets from p: the dense scheme's gather of the 7 × 7 cells around p's.
        let reach = 4.0 * r2 * (1.0 + 4.0 * SLOP);
        let mut near = Near::new();
        // On a torus, a point within 2.5r of a seam has neighbours across it: those come from
        // the torus gather, with the offsets the shortest way round.
        let torus = self.domain.torus();
        let seam = torus && {
            let m = 2.5 * r;
            !(px >= m && px < w - m && py >= m && py < h - m)
        };
        if seam {
            let side = (w, h);
            self.grid
                .gather_torus(px, py, reach, side, &self.points.positions, &mut near);
        } else {
            self.grid.gather7(px, py, reach, &mut near);
        }
        let near = &near;
        // The screen works as the gather does, in cell units and `f32`. A vertex it finds
        // DEEP r inside a disc has every nudge in that disc, whatever its error: the offsets'
        // (SLOP r a point, at most 21 SLOP r a crossing, see below) and the f32 arithmetic's
        // (under 1e-5 r), 3e-5 r in all against DEEP's 2e-4 r. Likewise one DEEP r off the
        // domain has every nudge off it.
        let rc = r / c;
        let (rc2, reach_c) = ((rc * rc) as f32, (reach / (c * c)) as f32);
        let deep = ((rc * (1.0 - DEEP)) * (rc * (1.0 - DEEP))) as f32;
        let slack = DEEP * rc;
        // Off the domain is settled, but a torus has no off.
        let (x0, x1, y0, y1) = if torus {
            (
                f32::NEG_INFINITY,
                f32::INFINITY,
                f32::NEG_INFINITY,
                f32::INFINITY,
            )
        } else {
            (
                (-px / c - slack) as f32,
                ((w - px) / c + slack) as f32,
                (-py / c - slack) as f32,
                ((h - py) / c + slack) as f32,
            )
        };
        let settled =
            |(x, y): (f32, f32)| x < x0 || x > x1 || y < y0 || y > y1 || near.holds((x, y), deep);
        let cells = |(x, y): (f64, f64)| ((x / c) as f32, (y / c) as f32);
        // Where the circles of p and of q (at `(qx, qy)` from p, d² away) cross: both
        // crossings, each with the way off it that leaves both discs.
        let cross = |(qx, qy): (f64, f64), d2: f64| {
            let half = math::sqrt((r2 - d2 * 0.25).max(0.0));
            let (nx, ny) = unit(-qy, qx);
            [-1.0, 1.0].map(|s| {
                (
                    (qx * 0.5 + s * half * nx, qy * 0.5 + s * half * ny),
                    (s * nx, s * ny),
                )
            })
        };
        let mut tries: [Vertex; MOST_VERTICES] = [((0.0, 0.0), (0.0, 0.0)); MOST_VERTICES];
        let mut n = 0;
        // Where p's circle crosses each earlier point's within 2r. Screened from q's offset where
        // the crossing is not shallow (its error is then at most about 21 SLOP r: the half-chord
        // is at least r/20); the rest, and every one to try, from q's true position.
        for (qx, qy, q) in near.points() {
            let d2 = qx * qx + qy * qy;
            if q as usize > i || d2 >= reach_c {
                continue;
            }
            // The crossings are q/2 ± half · (-qy, qx)/|q|, half² = rc² - d²/4.
            let e = rc2 - 0.25 * d2;
            if e >= rc2 / 400.0 {
                let k = math::sqrtf(e / d2);
                let (ax, ay) = (0.5 * qx, 0.5 * qy);
                if settled((ax - k * qy, ay + k * qx)) && settled((ax + k * qy, ay - k * qx)) {
                    continue;
                }
            }
            let (qx, qy) = self.points.xy(q);
            let mut t = (qx - px, qy - py);
            if torus {
                // The image of q the gather measured: the shortest way round.
                t = (shortest(t.0, w), shortest(t.1, h));
            }
            let d2 = t.0 * t.0 + t.1 * t.1;
            if d2 >= 4.0 * r2 {
                continue;
            }
            for (v, u) in cross(t, d2) {
                if !settled(cells(v)) {
                    tries[n] = (v, u);
                    n += 1;
                }
            }
        }
        // Where p's circle crosses the domain's edges: off the crossing, along the circle's
        // outward normal plus the edge's inward one. A torus has no edges.
        let edges = if torus { 0 } else { 4 };
        for &(horizontal, at, inward) in [
            (true, -py, 1.0),
            (true, h - py, -1.0),
            (false, -px, 1.0),
            (false, w - px, -1.0),
        ][..edges]
            .iter()
        {
            if at * at >= r2 {
                continue;
            }
            let along = math::sqrt(r2 - at * at);
            for sign in [-1.0, 1.0] {
                let v = if horizontal {
                    (sign * along, at)
                } else {
                    (at, sign * along)
                };
                let u = if horizontal {
                    unit(v.0 / r, v.1 / r + inward)
                } else {
                    unit(v.0 / r + inward, v.1 / r)
                };
                if !settled(cells(v)) {
                    tries[n] = (v, u);
                    n += 1;
                }
            }
        }
        tries[..n]
            .iter()
            .find_map(|&((vx, vy), u)| self.seed_off((px + vx, py + vy), u))
            .or_else(|| self.outline_gap((px, py)))
    }
}

#[cfg(all(test, feature = "std"))]
mod tests {
    use crate::{Options, Shape, Step};

    std::thread_local! {
        /// The spots `seed_off` tried on this thread (each test runs on its own).
        pub(super) static TRIED: core::cell::Cell<usize> = const { core::cell::Cell::new(0) };
    }

    /// A self-crossing ring of long random edges: one point's circle crosses hundreds of them.
    /// Each step of the pass tries at most `SPOTS_A_STEP` spots and one point's more (was: a
    /// step of 1024 points tried all their crossings, and took hundreds of milliseconds).
    #[test]
    fn a_step_of_the_pass_tries_a_bounded_number_of_spots_on_a_dense_outline() {
        let mut x = 1u64;
        let mut rnd = || {
            x = (x * 16807) % 2_147_483_647;
            x as f64 / 2_147_483_647.0
        };
        let ring: Vec<[f64; 2]> = (0..900).map(|_| [rnd() * 200.0, rnd() * 200.0]).collect();
        let mut s = Options::new(200.0, 200.0, 4.0)
            .seed(1)
            .maximal(true)
            .build_within(&Shape::polygon(vec![ring]))
            .unwrap();
        let (mut most, mut total) = (0, 0);
        loop {
            let before = TRIED.with(core::cell::Cell::get);
            let step = s.step();
            let spots = TRIED.with(core::cell::Cell::get) - before;
            (most, total) = (most.max(spots), total + spots);
            if matches!(step, Step::Done) {
                break;
            }
        }
        assert!(
            total > 65_536,
            "the pass tried only {total} spots: no test of the bound"
        );
        // One point's circle crosses a few hundred edges here; without the bound a step tried
        // all of its 1024 points' crossings, past this.
        assert!(
            most <= super::SPOTS_A_STEP + 2048,
            "one step tried {most} spots"
        );
    }
}

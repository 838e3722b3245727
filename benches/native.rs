//! Native benchmark: our sampler against the `fast_poisson` crate, same size, r and k.
//! `cargo bench --bench native` (plain harness: median of several runs, no criterion).
use poisson_tree::{DimsOptions, Options, Raster, Scheme};
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn rho(n: usize, w: f64, h: f64, r: f64) -> f64 {
    (n as f64 * r * r * 3f64.sqrt() / (2.0 * w * h)).sqrt()
}

fn run(name: &str, runs: usize, w: f64, h: f64, r: f64, mut f: impl FnMut() -> usize) -> f64 {
    let mut times = Vec::new();
    let mut n = 0;
    for _ in 0..runs {
        let t = Instant::now();
        n = std::hint::black_box(f());
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    let ms = median(times);
    let pps = n as f64 / ms * 1e3;
    println!(
        "{name:<28} {n:>9} pts {ms:>9.1} ms {:>8.2} Mpts/s  rho {:.4}",
        pps / 1e6,
        rho(n, w, h, r)
    );
    pps
}

fn main() {
    let (r, k) = (2.0, 30);
    let runs: usize = std::env::var("RUNS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(7);
    // `ONLY=maximal`: that section alone (for work on the pass).
    if std::env::var("ONLY").as_deref() == Ok("maximal") {
        maximal(r, runs);
        return;
    }
    // `ONLY=3d`: the three-dimensional section alone.
    if std::env::var("ONLY").as_deref() == Ok("3d") {
        three(runs);
        return;
    }
    // fast_poisson scales worse than linearly: at 4000 x 4000 one run did not finish in 4.5
    // minutes here, so it runs there only with PEER_LARGE=1 (once).
    let peer_large = std::env::var_os("PEER_LARGE").is_some();
    for &(w, h, peer_runs) in &[
        (1000.0, 1000.0, runs),
        (4000.0, 4000.0, usize::from(peer_large)),
    ] {
        println!(
            "native, {w}x{h}, r = {r}, k = {k}, median of {runs} runs (fast_poisson: {peer_runs})"
        );
        let ours = run("poisson-tree classic", runs, w, h, r, || {
            let mut s = Options::new(w, h, r).tries(k).build().unwrap();
            s.fill() as usize
        });
        run("poisson-tree dense", runs, w, h, r, || {
            let mut s = Options::new(w, h, r)
                .tries(k)
                .scheme(Scheme::Dense)
                .build()
                .unwrap();
            s.fill() as usize
        });
        if peer_runs == 0 {
            println!("fast_poisson 1.0: skipped at this size (PEER_LARGE=1 runs it)\n");
            continue;
        }
        let peer = run("fast_poisson 1.0", peer_runs, w, h, r, || {
            fast_poisson::Poisson2D::new()
                .with_dimensions([w, h], r)
                .with_samples(k)
                .iter()
                .count()
        });
        println!(
            "ratio classic / fast_poisson: {:.2}x (target 3x)\n",
            ours / peer
        );
    }
    maximal(r, runs);
    three(runs);
    scale(r, k);
}

/// Three dimensions against fast_poisson's `Poisson3D`, same box, r and k, runs interleaved;
/// the target is 10×. Two boxes: a cube and a flat slab (where more of the points are near a
/// face).
fn three(runs: usize) {
    for (extent, r) in [([100.0, 100.0, 100.0], 2.0), ([400.0, 400.0, 25.0], 2.0)] {
        let k = 30;
        println!("3-D, {extent:?}, r = {r}, k = {k}, medians of {runs} interleaved runs");
        let mut times = [Vec::new(), Vec::new(), Vec::new(), Vec::new()];
        let mut counts = [0; 4];
        for run in 0..runs {
            for (i, t) in times.iter_mut().enumerate() {
                let start = Instant::now();
                counts[i] = std::hint::black_box(match i {
                    0 => DimsOptions::new(extent, r)
                        .tries(k)
                        .seed(run as u64)
                        .build()
                        .unwrap()
                        .fill() as usize,
                    1 => DimsOptions::new(extent, r)
                        .tries(k)
                        .seed(run as u64)
                        .scheme(Scheme::Dense)
                        .build()
                        .unwrap()
                        .fill() as usize,
                    2 => fast_poisson::Poisson3D::new()
                        .with_dimensions(extent, r)
                        .with_samples(k)
                        .with_seed(run as u64)
                        .iter()
                        .count(),
                    // A field from r to 2r along the last axis (DimsOptions::variable).
                    _ => DimsOptions::new(extent, r)
                        .tries(k)
                        .seed(run as u64)
                        .variable(2.0 * r, |p: [f64; 3]| r * (1.0 + p[2] / extent[2]))
                        .build()
                        .unwrap()
                        .fill() as usize,
                });
                t.push(start.elapsed().as_secs_f64() * 1e3);
            }
        }
        let ms: Vec<f64> = times.iter().map(|t| median(t.clone())).collect();
        for (i, name) in [
            "poisson-tree classic",
            "poisson-tree dense",
            "fast_poisson 1.0",
            "poisson-tree field r..2r",
        ]
        .iter()
        .enumerate()
        {
            println!(
                "{name:<28} {:>9} pts {:>9.1} ms {:>8.2} Mpts/s",
                counts[i],
                ms[i],
                counts[i] as f64 / ms[i] / 1e3
            );
        }
        println!(
            "ratio of points a second, classic / fast_poisson: {:.2}x (target 10x)",
            (counts[0] as f64 / ms[0]) / (counts[2] as f64 / ms[2])
        );
        println!(
            "a field's time a point against one radius's (classic): {:.2}x\n",
            (ms[3] / counts[3] as f64) / (ms[0] / counts[0] as f64)
        );
    }
}

/// The four sets a maximal table compares: classic and dense, each without and with the pass.
const MAXIMAL_KINDS: [(&str, Scheme, bool); 4] = [
    ("classic", Scheme::Classic, false),
    ("classic, maximal", Scheme::Classic, true),
    ("dense", Scheme::Dense, false),
    ("dense, maximal", Scheme::Dense, true),
];

/// `runs` interleaved runs of `fill(scheme, maximal)` (which returns the points it placed) for
/// each of [`MAXIMAL_KINDS`]: each kind's points and median milliseconds.
fn interleaved(runs: usize, mut fill: impl FnMut(Scheme, bool) -> u32) -> Vec<(usize, f64)> {
    let mut times = vec![Vec::new(); MAXIMAL_KINDS.len()];
    let mut counts = vec![0; MAXIMAL_KINDS.len()];
    for _ in 0..runs {
        for (i, &(_, scheme, on)) in MAXIMAL_KINDS.iter().enumerate() {
            let t = Instant::now();
            counts[i] = std::hint::black_box(fill(scheme, on)) as usize;
            times[i].push(t.elapsed().as_secs_f64() * 1e3);
        }
    }
    counts
        .into_iter()
        .zip(times.into_iter().map(median))
        .collect()
}

/// Maximal sets (`Options::maximal`): time and ρ against plain classic and dense on the same
/// canvas, runs interleaved; the target is at most 1.5× classic's time. Then with a radius
/// raster (`Options::raster`): the pair rule's pass after the gap sweep, on a coarse raster
/// (pixels of many cells) and on one of a pixel a unit, radii 2 to 8.
fn maximal(r: f64, runs: usize) {
    let (w, h) = (1000.0, 1000.0);
    for k in [30, 10] {
        println!("maximal sets, {w}x{h}, r = {r}, k = {k}, medians of {runs} interleaved runs");
        let rows = interleaved(runs, |scheme, on| {
            let mut s = Options::new(w, h, r)
                .tries(k)
                .scheme(scheme)
                .maximal(on)
                .build()
                .unwrap();
            s.fill()
        });
        for (&(name, _, _), &(n, ms)) in MAXIMAL_KINDS.iter().zip(&rows) {
            println!(
                "{name:<28} {n:>9} pts {ms:>9.1} ms  rho {:.4}  {:.2}x classic's time",
                rho(n, w, h, r),
                ms / rows[0].1
            );
        }
        println!();
    }
    for (cols, rows) in [(64, 64), (1000, 1000)] {
        let data: Vec<f32> = (0..cols * rows)
            .map(|k| {
                let (i, j) = ((k % cols) as f32, (k / cols) as f32);
                let t = ((i * 64.0 / cols as f32 * 0.8).sin()
                    * (j * 64.0 / rows as f32 * 0.7).cos())
                .abs();
                2.0 + 6.0 * t
            })
            .collect();
        println!(
            "maximal sets with radii, {w}x{h}, a {cols}x{rows} raster of radii 2 to 8, k = 30, medians of {runs} interleaved runs"
        );
        let table = interleaved(runs, |scheme, on| {
            let raster = Raster::new(w, h, cols, rows, data.clone()).unwrap();
            let mut s = Options::new(w, h, 2.0)
                .scheme(scheme)
                .maximal(on)
                .raster(raster)
                .build()
                .unwrap();
            s.fill()
        });
        for (i, (&(name, _, _), &(n, ms))) in MAXIMAL_KINDS.iter().zip(&table).enumerate() {
            println!(
                "{name:<28} {n:>9} pts {ms:>9.1} ms  {:.2}x its scheme's time without",
                ms / table[i & !1].1
            );
        }
        println!();
    }
}

/// Native scale: about 1 M and 10 M points, the cell cap raised (`Options::max_cells`); Mpts/s
/// at each (10 M should be within 25 % of 1 M: the step is O(1), only cache misses grow) and
/// the memory a sampler holds per point it placed.
fn scale(r: f64, k: u32) {
    let runs: usize = std::env::var("RUNS_SCALE")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(3);
    println!("native scale, r = {r}, k = {k}, the cell cap raised to 2^27, median of {runs} runs");
    for scheme in [Scheme::Classic, Scheme::Dense] {
        // Saturated density: about 0.62 / r² classic, 0.87 / r² dense.
        let density = if scheme == Scheme::Classic {
            0.62
        } else {
            0.87
        };
        let mut at = Vec::new();
        for target in [1e6, 1e7] {
            let side = (target * r * r / density).sqrt().round();
            let o = Options::new(side, side, r)
                .tries(k)
                .scheme(scheme)
                .max_cells(1 << 27);
            let (mut bytes, mut placed) = (0, 0);
            let name = format!("{scheme:?} {side}x{side}");
            let pps = run(&name, runs, side, side, r, || {
                let mut s = o.build().unwrap();
                let n = s.fill() as usize;
                (bytes, placed) = (s.memory_bytes(), n);
                n
            });
            println!(
                "{:<28} {:.1} bytes held per point placed ({:.0} MiB)",
                "",
                bytes as f64 / placed.max(1) as f64,
                bytes as f64 / 1048576.0
            );
            at.push(pps);
        }
        println!(
            "{scheme:?}: Mpts/s at 10 M is {:.0} % of 1 M (target >= 75 %)\n",
            100.0 * at[1] / at[0]
        );
    }
}

//! Native scale: a raised cell cap (`Options::max_cells`) admits grids past the wasm default,
//! and the sets there are as valid as anywhere; the cap itself is checked like any option.
use crate::common;

use poisson_tree::{CELL_LIMIT, Error, MAX_CELLS, Options, Scheme};

#[test]
fn a_raised_cap_admits_what_the_default_refuses_and_the_set_is_valid() {
    // 8.8 M cells: over the default cap, under 2^24.
    let o = Options::new(4200.0, 4200.0, 2.0).seed(3).tries(5);
    assert!(matches!(o.check(), Err(Error::TooManyCells(c)) if c > MAX_CELLS as f64));
    // Classic only: the dense scheme shares the grid, and validating its 3.6 M points' edges
    // for crossings takes 20 s here (the 10 M runs are in `cargo bench --bench native`).
    let mut s = o
        .scheme(Scheme::Classic)
        .max_cells(1 << 24)
        .build()
        .unwrap();
    let (cols, rows) = s.grid_size();
    assert!((cols * rows) as u64 > MAX_CELLS);
    s.fill();
    assert!(s.len() > 1_500_000, "{} points", s.len());
    common::validate(&s);
}

#[test]
fn the_cap_is_an_option_checked_like_the_others() {
    let o = Options::new(9.0, 9.0, 1.0);
    for bad in [0, CELL_LIMIT + 1, u64::MAX] {
        assert_eq!(o.max_cells(bad).check(), Err(Error::MaxCells(bad)));
        assert!(o.max_cells(bad).build().is_err());
    }
    assert_eq!(o.max_cells(CELL_LIMIT).check(), Ok(()));
    assert!(Error::MaxCells(0).message().contains("max_cells"));
    // A lower cap refuses what the default admits, and the message says there is a cap.
    match Options::new(100.0, 100.0, 1.0).max_cells(100).build() {
        Err(e @ Error::TooManyCells(_)) => assert!(e.to_string().contains("cap")),
        other => panic!("{other:?}"),
    }
    // The cap moves nothing else: the same seed gives the same points under any cap that fits.
    let (mut a, mut b) = (
        Options::new(300.0, 200.0, 3.0).seed(8).build().unwrap(),
        Options::new(300.0, 200.0, 3.0)
            .seed(8)
            .max_cells(CELL_LIMIT)
            .build()
            .unwrap(),
    );
    a.fill();
    b.fill();
    assert_eq!(a.positions(), b.positions());
}

//! White-box: the banded layout (`BAND` in src/grid.rs). Which grids are banded, and that every
//! window a test reads (columns and rows −3 to +3 of its centre cell, in the centre's band)
//! holds exactly the grid's cells there: the copies are where the windows look for them. (The
//! gather's eighth column, +4, is read and its bit dropped: it need only be in the arrays.)

use super::*;
use crate::candidates::{Gen, unit};
use rand::{Rng, SeedableRng};

#[test]
fn large_grids_are_banded_and_small_or_narrow_ones_are_not() {
    // 1000² at r = 2 (0.5 M cells): one band, the plain layout.
    assert_eq!(Grid::layout(708, 708), (1, 714));
    // 1920 × 1080 and 4000² at r = 2.
    assert_eq!(Grid::layout(1358, 764), (22, BAND + 6));
    assert_eq!(Grid::layout(2829, 2829), (45, BAND + 6));
    // Two bands for 65 columns would take twice the memory of one.
    assert_eq!(Grid::layout(65, 100_000), (1, 71));
}

#[test]
fn every_window_of_a_banded_grid_holds_the_cells_it_covers() {
    let mut rng = Gen::seed_from_u64(8);
    // 1,415 × 1,132 cells: 23 bands, the last one partly empty.
    let (w, h, r) = (1000.0, 800.0, 1.0);
    let mut g = Grid::new(w, h, r, crate::MAX_CELLS).unwrap();
    assert!(g.shift > 0, "banded");
    // About one cell in four holds a point; `want` is the plain grid, one entry a cell.
    let mut want = vec![EMPTY; g.cols * g.rows];
    for index in 0..400_000 {
        let (x, y) = (unit(&mut rng) * w, unit(&mut rng) * h);
        let (i, j) = g.cell_of(x, y);
        if want[j * g.cols + i] == EMPTY {
            want[j * g.cols + i] = index;
            g.insert(x, y, index);
        }
    }
    let at = |i: isize, j: isize| {
        let inside = (0..g.cols as isize).contains(&i) && (0..g.rows as isize).contains(&j);
        if inside {
            want[j as usize * g.cols + i as usize]
        } else {
            EMPTY
        }
    };
    for _ in 0..20_000 {
        // Half the centres within 3 columns of a band's edge, the rest anywhere.
        let i = super::exactness::column(&mut rng, &g, 0, 0);
        let j = (rng.next_u64() % g.rows as u64) as usize;
        let centre = g.slot(i, j);
        let eighth = centre + 3 * g.stride + 4;
        assert!(eighth < g.cells.len() && eighth < g.lx.len() && eighth < g.ly.len());
        for dj in -3..=3isize {
            for di in -3..=3isize {
                let s = centre.wrapping_add_signed(dj * g.stride as isize + di);
                let got = g.cells[s];
                let expected = at(i as isize + di, j as isize + dj);
                assert_eq!(got, expected, "window of ({i}, {j}) at ({di}, {dj})");
                let offsets_empty = g.lx[s] == FAR && g.ly[s] == FAR;
                assert_eq!(
                    offsets_empty,
                    expected == EMPTY,
                    "offsets of ({i}, {j}) + ({di}, {dj})"
                );
            }
        }
    }
}

//! Construction errors: each bad option is named; the cell cap stops runaway memory.
use poisson_tree::{Error, MAX_CELLS, MAX_TRIES, Options};

#[test]
fn each_bad_option_gets_its_error() {
    let bad = |o: Options| o.build().unwrap_err();
    for v in [0.0, -0.0, -1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(matches!(bad(Options::new(v, 10.0, 1.0)), Error::Width(_)));
        assert!(matches!(bad(Options::new(10.0, v, 1.0)), Error::Height(_)));
        assert!(matches!(bad(Options::new(10.0, 10.0, v)), Error::Radius(_)));
    }
    assert!(matches!(
        bad(Options::new(10.0, 10.0, 1e-101)),
        Error::Radius(_)
    ));
    assert!(matches!(
        bad(Options::new(10.0, 10.0, 1e101)),
        Error::Radius(_)
    ));
    assert_eq!(bad(Options::new(10.0, 10.0, 1.0).tries(0)), Error::Tries(0));
    assert_eq!(
        bad(Options::new(10.0, 10.0, 1.0).tries(MAX_TRIES + 1)),
        Error::Tries(MAX_TRIES + 1)
    );
    assert!(
        Options::new(10.0, 10.0, 1.0)
            .tries(MAX_TRIES)
            .build()
            .is_ok()
    );
    for e in [
        Error::Width(0.0),
        Error::Height(0.0),
        Error::Radius(0.0),
        Error::Tries(0),
        Error::TooManyCells(1e9),
    ] {
        let name = ["width", "height", "radius", "tries", "radius too small"]
            .iter()
            .find(|n| e.message().contains(*n));
        assert!(name.is_some(), "{e} names no option");
        assert!(e.to_string().starts_with(e.message()));
    }
}

#[test]
fn the_cell_cap_admits_its_limit_and_refuses_past_it() {
    // A 4K canvas at r = 2 fits; 8K at r = 2 (16.6 M cells) does not.
    assert!(Options::new(3840.0, 2160.0, 2.0).build().is_ok());
    match Options::new(7680.0, 4320.0, 2.0).build() {
        Err(Error::TooManyCells(c)) => assert!(c > MAX_CELLS as f64),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        Options::new(1e300, 1e300, 1.0).build(),
        Err(Error::TooManyCells(_))
    ));
    // Exactly at the cap: a 2048 × 4096 cell grid.
    let c = 1.0 / 2f64.sqrt() * (1.0 - 1e-12);
    assert!(Options::new(2048.0 * c, 4096.0 * c, 1.0).build().is_ok());
    assert!(Options::new(2049.0 * c, 4096.0 * c, 1.0).build().is_err());
}

/// Issue 34 (F9): a value is printed short, as JS would (was: 1e300 as 301 digits).
#[test]
fn display_prints_the_value_short() {
    let got = |e: Error| {
        e.to_string()
            .rsplit("(got ")
            .next()
            .unwrap()
            .trim_end_matches(')')
            .to_string()
    };
    // The cells 1e300 × 10 at r 1 would need.
    assert_eq!(
        got(Options::new(1e300, 10.0, 1.0).build().unwrap_err()),
        "2.121320343561764e301"
    );
    assert_eq!(
        got(Options::new(10.0, 10.0, 1e300).build().unwrap_err()),
        "1e300"
    );
    assert_eq!(
        got(Options::new(-2.5, 10.0, 1.0).build().unwrap_err()),
        "-2.5"
    );
    assert_eq!(
        got(Options::new(10.0, 10.0, 1e-300).build().unwrap_err()),
        "1e-300"
    );
    assert_eq!(
        got(Options::new(f64::NAN, 10.0, 1.0).build().unwrap_err()),
        "NaN"
    );
    assert_eq!(
        got(Options::new(10.0, f64::INFINITY, 1.0).build().unwrap_err()),
        "inf"
    );
}

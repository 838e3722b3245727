//! Bridson's count: with one seed, every point is accepted once and retired once, so the run
//! takes exactly 2N - 1 iterations (the seed was not accepted by an iteration).
use poisson_tree::{Options, Scheme, Step};

#[test]
fn one_seed_takes_exactly_2n_minus_1_iterations() {
    for (seed, scheme) in [
        (1, Scheme::Classic),
        (2, Scheme::Dense),
        (3, Scheme::Classic),
    ] {
        let mut s = Options::new(320.0, 200.0, 5.0)
            .seed(seed)
            .scheme(scheme)
            .build()
            .unwrap();
        s.add_seed(160.0, 100.0, 0).unwrap();
        let (mut accepted, mut retired, mut iterations) = (0u64, 0u64, 0u64);
        loop {
            match s.step() {
                Step::Accepted(_) => accepted += 1,
                Step::Retired(_) => retired += 1,
                Step::Done => break,
                other => unreachable!("a new step kind: {other:?}"),
            }
            iterations += 1;
        }
        let n = s.len() as u64;
        assert_eq!(iterations, 2 * n - 1);
        assert_eq!((accepted, retired), (n - 1, n));
        assert_eq!(s.iterations(), iterations);
        assert_eq!(s.step(), Step::Done, "done stays done");
        assert_eq!(s.iterations(), iterations, "Done is not an iteration");
    }
}

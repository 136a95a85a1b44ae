//! Each sampler's distribution, tested statistically, and the empty-set fallbacks.
use cnrrt_core::{
    Bounds, ConvexHybrid, CornerSets, Ellipse, Informed, Mixture, Neural, NeuralInformed, Point,
    PointSet, Problem, SampleContext, Sampler, SeededRng, Uniform, Validity,
};

/// A 100×60 world with a disc obstacle of radius 10 at (50, 30).
struct Disc;
impl Validity for Disc {
    fn is_valid_point(&self, p: &Point) -> bool {
        (p - Point::new(50.0, 30.0)).norm() > 10.0
    }
    fn is_valid_segment(&self, a: &Point, b: &Point) -> bool {
        (0..=100).all(|i| self.is_valid_point(&(a + (b - a) * (i as f64 / 100.0))))
    }
}

fn problem() -> Problem {
    let bounds = Bounds::new(Point::new(0.0, 0.0), Point::new(100.0, 60.0)).unwrap();
    Problem::new(Point::new(10.0, 30.0), Point::new(90.0, 30.0), bounds).unwrap()
}

fn ctx<'a>(problem: &'a Problem, best: Option<f64>) -> SampleContext<'a> {
    SampleContext {
        problem,
        validity: &Disc,
        iteration: 0,
        best_cost: best,
    }
}

const N: usize = 40_000;

/// A binomial count within 5 standard deviations of `n·p`.
fn assert_fraction(count: usize, n: usize, p: f64, what: &str) {
    let mean = n as f64 * p;
    let sd = (n as f64 * p * (1.0 - p)).sqrt().max(1.0);
    assert!(
        (count as f64 - mean).abs() <= 5.0 * sd,
        "{what}: {count} of {n}, expected about {mean:.0} (p = {p})"
    );
}

#[test]
fn uniform_covers_the_free_space_evenly() {
    let pb = problem();
    let c = ctx(&pb, None);
    let mut rng = SeededRng::new(1);
    let mut left = 0;
    for _ in 0..N {
        let p = Uniform.sample(&c, &mut rng);
        assert!(pb.bounds.contains(&p));
        assert!(
            Disc.is_valid_point(&p),
            "32 tries on a 95%-free map always succeed here"
        );
        left += usize::from(p.x < 50.0);
    }
    // The free space is symmetric about x = 50.
    assert_fraction(left, N, 0.5, "left half");
}

#[test]
fn informed_never_leaves_its_ellipse_and_is_uniform_inside() {
    let pb = problem();
    let best = 100.0;
    let e = Ellipse::new(pb.start, pb.goal, best).unwrap();
    let c = ctx(&pb, Some(best));
    let mut rng = SeededRng::new(2);
    let (mut above, mut inner) = (0, 0);
    // Semi-axes 50 and 30; the inner ellipse with half the semi-axes has a quarter of the area.
    for _ in 0..N {
        let p = Informed.sample(&c, &mut rng);
        assert!(e.contains(&p), "{p:?} outside the ellipse");
        assert!(pb.bounds.contains(&p));
        assert!(Disc.is_valid_point(&p));
        above += usize::from(p.y < 30.0);
        let (u, v) = ((p.x - 50.0) / 25.0, (p.y - 30.0) / 15.0);
        inner += usize::from(u * u + v * v <= 1.0);
    }
    assert_fraction(above, N, 0.5, "upper half");
    // The disc (area π·100) removes part of the inner ellipse (area π·375): of the free area
    // π(1500 − 100), the inner free part is π(375 − 100).
    assert_fraction(inner, N, 275.0 / 1400.0, "inner ellipse");
    // No solution yet: plain uniform.
    let p = Informed.sample(&ctx(&pb, None), &mut rng);
    assert!(pb.bounds.contains(&p));
}

#[test]
fn mixture_and_neural_draw_the_predicted_set_alpha_of_the_time() {
    let pb = problem();
    let c = ctx(&pb, None);
    let predicted = vec![Point::new(20.5, 5.5), Point::new(70.25, 50.75)];
    let is_predicted = |p: &Point| predicted.contains(p);
    for alpha in [0.0, 0.3, 0.5, 1.0] {
        let neural = Neural::new(predicted.clone(), alpha).unwrap();
        let mixture = Mixture::new(PointSet::new(predicted.clone()), Uniform, alpha).unwrap();
        let mut rng = SeededRng::new(3);
        let hits = (0..N)
            .filter(|_| is_predicted(&neural.sample(&c, &mut rng)))
            .count();
        assert_fraction(hits, N, alpha, "neural");
        let hits = (0..N)
            .filter(|_| is_predicted(&mixture.sample(&c, &mut rng)))
            .count();
        assert_fraction(hits, N, alpha, "mixture");
    }
    // An empty prediction is uniform.
    let empty = Neural::paper(vec![]);
    let mut rng = SeededRng::new(4);
    assert!((0..100).all(|_| pb.bounds.contains(&empty.sample(&c, &mut rng))));
}

#[test]
fn neural_informed_stays_in_the_ellipse_once_solved() {
    let pb = problem();
    // One predicted point inside the 90-ellipse, one far outside it.
    let inside = Point::new(50.0, 45.0);
    let outside = Point::new(50.0, 2.0);
    let s = NeuralInformed::new(vec![inside, outside], 0.5).unwrap();
    let best = 90.0;
    let e = Ellipse::new(pb.start, pb.goal, best).unwrap();
    assert!(e.contains(&inside) && !e.contains(&outside));
    let mut rng = SeededRng::new(5);
    let c = ctx(&pb, Some(best));
    let mut hits = 0;
    for _ in 0..N {
        let p = s.sample(&c, &mut rng);
        assert!(e.contains(&p));
        hits += usize::from(p == inside);
    }
    // Half the draws are guided; a guided draw picks `inside` within 32 tries (all but 2^-32).
    assert_fraction(hits, N, 0.5, "guided inside the ellipse");
    // Before a solution it is Neural: `outside` appears too.
    let c = ctx(&pb, None);
    let far = (0..N).filter(|_| s.sample(&c, &mut rng) == outside).count();
    assert_fraction(far, N, 0.25, "predicted outside point before a solution");
}

fn corner_sets() -> CornerSets {
    CornerSets {
        predicted: vec![Point::new(30.0, 30.0), Point::new(35.0, 20.0)],
        inside: vec![
            Point::new(60.0, 35.0),
            Point::new(62.0, 25.0),
            Point::new(64.0, 28.0),
        ],
        outside: vec![Point::new(5.0, 5.0), Point::new(95.0, 55.0)],
    }
}

fn which_set(sets: &CornerSets, p: &Point) -> usize {
    if sets.outside.contains(p) {
        0
    } else if sets.predicted.contains(p) {
        1
    } else if sets.inside.contains(p) {
        2
    } else {
        panic!("{p:?} is not a corner")
    }
}

#[test]
fn convex_hybrid_follows_the_paper_s_probabilities() {
    let pb = problem();
    let c = ctx(&pb, None);
    let sets = corner_sets();
    for (ae, ap) in [(0.2, 0.5), (0.0, 1.0), (0.5, 0.25), (1.0, 0.0)] {
        let s = ConvexHybrid::new(sets.clone(), ae, ap).unwrap();
        let mut counts = [0usize; 3];
        let mut rng = SeededRng::new(6);
        for _ in 0..N {
            counts[which_set(&sets, &s.sample(&c, &mut rng))] += 1;
        }
        let expected = [ae, (1.0 - ae) * ap, (1.0 - ae) * (1.0 - ap)];
        for k in 0..3 {
            assert_fraction(
                counts[k],
                N,
                expected[k],
                &format!("set {k} at ({ae}, {ap})"),
            );
        }
    }
}

#[test]
fn convex_hybrid_shares_out_empty_sets_and_never_loops() {
    let pb = problem();
    let c = ctx(&pb, None);
    let mut rng = SeededRng::new(7);
    // No predicted corners: C_ro keeps 0.2 / (0.2 + 0.4), C_ri the rest.
    let sets = CornerSets {
        predicted: vec![],
        ..corner_sets()
    };
    let s = ConvexHybrid::paper(sets.clone());
    let out = (0..N)
        .filter(|_| which_set(&sets, &s.sample(&c, &mut rng)) == 0)
        .count();
    assert_fraction(out, N, 1.0 / 3.0, "C_ro with C_p empty");
    // Only C_ro has corners, but α_explore = 0: its corners are still used.
    let only_out = CornerSets {
        outside: corner_sets().outside,
        ..Default::default()
    };
    let s = ConvexHybrid::new(only_out.clone(), 0.0, 0.5).unwrap();
    assert!((0..1000).all(|_| only_out.outside.contains(&s.sample(&c, &mut rng))));
    // No corners at all: uniform in the bounds.
    let s = ConvexHybrid::paper(CornerSets::default());
    assert_eq!(s.probabilities(), [0.0, 0.0, 0.0]);
    assert!((0..1000).all(|_| pb.bounds.contains(&s.sample(&c, &mut rng))));
}

#[test]
fn bad_probabilities_are_errors() {
    for bad in [-0.01, 1.01, f64::NAN, f64::INFINITY] {
        assert!(Neural::new(vec![], bad).is_err());
        assert!(NeuralInformed::new(vec![], bad).is_err());
        assert!(ConvexHybrid::new(CornerSets::default(), bad, 0.5).is_err());
        assert!(ConvexHybrid::new(CornerSets::default(), 0.5, bad).is_err());
        assert!(Mixture::new(Uniform, Informed, bad).is_err());
    }
    let err = Neural::new(vec![], 2.0).unwrap_err().to_string();
    assert!(err.contains("alpha") && err.contains("[0, 1]"), "{err}");
}

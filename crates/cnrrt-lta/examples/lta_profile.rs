//! x
use cnrrt_core::{Point, Problem};
use cnrrt_corners::generate::Scenario;
use cnrrt_grid::io;
use std::time::Instant;
fn med(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    (v[(v.len() - 1) / 2] + v[v.len() / 2]) / 2.0
}
fn main() {
    let dir = std::path::PathBuf::from("fixtures/maps");
    let scenarios: Vec<Scenario> =
        serde_json::from_str(&std::fs::read_to_string(dir.join("scenarios.json")).unwrap())
            .unwrap();
    let mut tot = vec![];
    for s in scenarios {
        let grid = io::load_map(dir.join(&s.map))
            .unwrap()
            .inflate(s.margin)
            .unwrap();
        let p = Problem::new(
            Point::new(s.start[0], s.start[1]),
            Point::new(s.goal[0], s.goal[1]),
            grid.bounds(),
        )
        .unwrap();
        let mut c = vec![];
        let mut exp = 0;
        let mut len = 0.0;
        for _ in 0..200 {
            let t = Instant::now();
            let r = cnrrt_lta::lta_star(&grid, &p).unwrap();
            c.push(t.elapsed().as_secs_f64() * 1e3);
            exp = r.solution.iterations;
            len = r.solution.length;
        }
        let m = med(c);
        tot.push(m);
        println!("{:<16} {:.3} ms expanded {} len {:.4}", s.map, m, exp, len);
    }
    let mut t2 = tot.clone();
    t2.sort_by(|a, b| a.partial_cmp(b).unwrap());
    println!(
        "median {:.3} p95 {:.3} sum {:.2}",
        med(tot.clone()),
        t2[16],
        tot.iter().sum::<f64>()
    );
}

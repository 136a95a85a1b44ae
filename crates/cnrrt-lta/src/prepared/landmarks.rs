//! The prepared map's heuristic: exact corner-path distances from a few landmark corners
//! (ALT: A*, landmarks, triangle inequality), with per-query bounds at the goal.
//!
//! **Why it is admissible and consistent.** Let `D(L, v)` be the length of the shortest
//! corner path from landmark `L` to corner `v` in the corner graph (Dijkstra over its
//! edges). It is a shortest-path metric, so on every edge `v–w` the search uses,
//! `|D(L, v) − D(L, w)| ≤ |vw|`: any function `φ(D(L, ·))` with `φ` 1-Lipschitz is
//! consistent on corner–corner edges. The goal is not a corner; the search reaches it from a
//! corner `u` that sees it, along the segment `ug`. With `V` the corners that see the goal
//! (and are reachable from `L`), take
//!
//! - `near = min over u ∈ V of D(L, u) + |ug|` (the corner-path distance from `L` to the
//!   goal), and
//! - `far = max over u ∈ V of D(L, u) − |ug|`,
//!
//! and `h_L(v) = max(near − D(L, v), D(L, v) − far, 0)`, 1-Lipschitz in `D(L, v)`. On a last
//! edge `u → g` with `u ∈ V`: `near − D(L, u) ≤ |ug|` and `D(L, u) − far ≤ |ug|` by the
//! definitions, so `h_L(u) ≤ |ug| + h(g)` with `h(g) = 0`. Consistent on every edge and zero
//! at the goal, `h_L` is admissible, and so is the maximum over the landmarks and the
//! straight line. (`far` is not `near`: the corner graph has no node at the goal, so two
//! corners that both see the goal can be far apart in it — the goal may sit in a passage
//! without corners.) A corner that no landmark reaches gets 0 from every landmark; a corner
//! cannot be joined by an edge to one in another component, so consistency holds there too.
//!
//! Floating point: `D` comes from sums of rounded lengths, so the bounds hold up to a few
//! ulps per edge, far below the 1e-9 the tests allow.
use super::graph::{CornerGraph, CornerSet};
use crate::nodes::distance;
use cnrrt_core::Point;
use std::cmp::Ordering;
use std::collections::{BinaryHeap, VecDeque};

/// Distances from each landmark to every corner, node-major (`dist[v * count + l]`) so that
/// one corner's bounds are one cache line; `f64::INFINITY` where a landmark does not reach.
pub(super) struct Landmarks {
    count: usize,
    dist: Vec<f64>,
}

/// The per-query bounds at the goal, one pair per landmark (`near`, `far` above); `near` is
/// infinite for a landmark that reaches no corner seeing the goal (it then bounds nothing).
pub(super) struct GoalBounds {
    near: Vec<f64>,
    far: Vec<f64>,
}

/// A Dijkstra queue entry, smallest distance first (ties to the lower id: deterministic).
#[derive(PartialEq)]
struct Item(f64, u32);

impl Eq for Item {}

impl Ord for Item {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// Shortest corner-path distances from `source` over `graph`.
fn dijkstra(graph: &CornerGraph, points: &[Point], source: u32) -> Vec<f64> {
    let mut d = vec![f64::INFINITY; graph.len()];
    let mut open = BinaryHeap::new();
    d[source as usize] = 0.0;
    open.push(Item(0.0, source));
    while let Some(Item(du, u)) = open.pop() {
        if du > d[u as usize] {
            continue;
        }
        let p = points[u as usize];
        for &w in graph.neighbours(u) {
            let dw = du + distance(&p, &points[w as usize]);
            if dw < d[w as usize] {
                d[w as usize] = dw;
                open.push(Item(dw, w));
            }
        }
    }
    d
}

/// The corners of the graph's largest component (the most corners; ties to the one holding
/// the lowest id), found by breadth-first search.
fn largest_component(graph: &CornerGraph) -> Vec<u32> {
    let n = graph.len();
    let mut seen = vec![false; n];
    let mut best: Vec<u32> = Vec::new();
    let mut queue = VecDeque::new();
    for s in 0..n {
        if seen[s] {
            continue;
        }
        seen[s] = true;
        queue.push_back(s as u32);
        let mut component = Vec::new();
        while let Some(u) = queue.pop_front() {
            component.push(u);
            for &w in graph.neighbours(u) {
                if !seen[w as usize] {
                    seen[w as usize] = true;
                    queue.push_back(w);
                }
            }
        }
        if component.len() > best.len() {
            best = component;
        }
    }
    best
}

impl Landmarks {
    /// Up to `count` landmarks in the graph's largest component, chosen farthest first:
    /// the corner farthest from an arbitrary one, then each time the corner farthest from
    /// all landmarks so far (spread out, they bound queries in every direction). Costs
    /// `count + 1` Dijkstra runs.
    pub(super) fn select(graph: &CornerGraph, corners: &CornerSet, count: usize) -> Self {
        let component = largest_component(graph);
        let count = count.min(component.len());
        let points = &corners.points;
        let mut dist = vec![f64::INFINITY; graph.len() * count];
        if count == 0 {
            return Self { count, dist };
        }
        // Farthest by corner-path distance; ties to the lower id.
        let farthest = |closest: &[f64]| {
            component
                .iter()
                .copied()
                .fold((component[0], -1.0), |best, v| {
                    let d = closest[v as usize];
                    if d > best.1 { (v, d) } else { best }
                })
                .0
        };
        let mut closest = dijkstra(graph, points, component[0]);
        let mut next = farthest(&closest);
        closest.fill(f64::INFINITY);
        for l in 0..count {
            let d = dijkstra(graph, points, next);
            for (v, &dv) in d.iter().enumerate() {
                dist[v * count + l] = dv;
                closest[v] = closest[v].min(dv);
            }
            next = farthest(&closest);
        }
        Self { count, dist }
    }

    /// The number of landmarks.
    pub(super) fn count(&self) -> usize {
        self.count
    }

    /// The bounds at `goal` from the corners that see it.
    pub(super) fn goal_bounds(
        &self,
        points: &[Point],
        sees_goal: &[u32],
        goal: &Point,
    ) -> GoalBounds {
        let mut near = vec![f64::INFINITY; self.count];
        let mut far = vec![f64::NEG_INFINITY; self.count];
        for &u in sees_goal {
            let r = distance(&points[u as usize], goal);
            let row = &self.dist[u as usize * self.count..(u as usize + 1) * self.count];
            for (l, &d) in row.iter().enumerate() {
                if d.is_finite() {
                    near[l] = near[l].min(d + r);
                    far[l] = far[l].max(d - r);
                }
            }
        }
        GoalBounds { near, far }
    }

    /// The largest landmark bound `max_L h_L(v)` for corner `v` (0 without landmarks).
    pub(super) fn bound(&self, v: u32, goal: &GoalBounds) -> f64 {
        let row = &self.dist[v as usize * self.count..(v as usize + 1) * self.count];
        let mut h = 0.0f64;
        for ((&d, &near), &far) in row.iter().zip(&goal.near).zip(&goal.far) {
            // Unreached by this landmark, or the landmark reaches no corner seeing the goal:
            // no bound (infinities would give NaN or a false ∞).
            if d.is_finite() && near.is_finite() {
                h = h.max(near - d).max(d - far);
            }
        }
        h
    }
}

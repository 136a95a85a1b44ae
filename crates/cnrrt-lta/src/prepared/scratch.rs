//! Reusable search buffers: a query allocates nothing once a buffer of its map's size is in
//! the pool, and resets nothing in bulk (a generation stamp marks what this query wrote).
use crate::path::NO_PARENT;
use crate::queue::Entry;
use std::collections::BinaryHeap;
use std::sync::Mutex;

/// One node's search state; valid only when `stamp` is the buffer's current one.
#[derive(Clone, Copy)]
pub(super) struct NodeState {
    stamp: u32,
    pub(super) closed: bool,
    pub(super) sees_goal: bool,
    pub(super) g: f64,
    /// The heuristic, computed on first use (`NaN` before).
    pub(super) h: f64,
    pub(super) parent: u32,
}

impl NodeState {
    const FRESH: NodeState = NodeState {
        stamp: 0,
        closed: false,
        sees_goal: false,
        g: f64::INFINITY,
        h: f64::NAN,
        parent: NO_PARENT,
    };
}

/// The buffers of one query.
pub(super) struct Scratch {
    stamp: u32,
    nodes: Vec<NodeState>,
    /// The open list.
    pub(super) open: BinaryHeap<Entry>,
    /// The corners that see the goal.
    pub(super) sees_goal: Vec<u32>,
}

impl Scratch {
    fn new() -> Self {
        Self {
            stamp: 0,
            nodes: Vec::new(),
            open: BinaryHeap::new(),
            sees_goal: Vec::new(),
        }
    }

    /// Starts a query over `n` nodes: every node reads as fresh.
    pub(super) fn begin(&mut self, n: usize) {
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 || self.nodes.len() != n {
            // A new size, or the stamp wrapped (once in 2³² queries): reset for real.
            self.nodes.clear();
            self.nodes.resize(n, NodeState::FRESH);
            self.stamp = 1;
        }
        self.open.clear();
        self.sees_goal.clear();
    }

    /// Node `v`'s state in this query (fresh if the query has not touched it).
    pub(super) fn node(&mut self, v: u32) -> &mut NodeState {
        let stamp = self.stamp;
        let s = &mut self.nodes[v as usize];
        if s.stamp != stamp {
            *s = NodeState {
                stamp,
                ..NodeState::FRESH
            };
        }
        s
    }

    /// Node `v`'s parent in this query (`NO_PARENT` if untouched), for rebuilding the path.
    pub(super) fn parent(&self, v: u32) -> u32 {
        match self.nodes.get(v as usize) {
            Some(s) if s.stamp == self.stamp => s.parent,
            _ => NO_PARENT,
        }
    }
}

/// Buffers kept between queries, one per query running at once: a query takes one (or makes
/// one) and gives it back, so concurrent queries never share a buffer.
pub(super) struct Pool(Mutex<Vec<Scratch>>);

impl Pool {
    pub(super) fn new() -> Self {
        Self(Mutex::new(Vec::new()))
    }

    pub(super) fn take(&self) -> Scratch {
        // A poisoned lock only means another query panicked mid-push; the buffers are
        // still whole (each query resets its own), so keep using them.
        let mut pool = self.0.lock().unwrap_or_else(|e| e.into_inner());
        pool.pop().unwrap_or_else(Scratch::new)
    }

    pub(super) fn give(&self, s: Scratch) {
        let mut pool = self.0.lock().unwrap_or_else(|e| e.into_inner());
        pool.push(s);
    }
}

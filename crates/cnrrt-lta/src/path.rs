//! Rebuilding a path from a search's parent links: the one helper every search uses.

/// The parent of a search's root.
pub(crate) const NO_PARENT: u32 = u32::MAX;

/// The nodes from the root to `end`, root first, following `parent` until [`NO_PARENT`].
///
/// A search writes each parent once, when it closes the child, so the links form a tree;
/// the walk still stops after `limit` nodes (the node count) so that a broken link can
/// never loop forever.
pub(crate) fn trace(end: u32, limit: usize, parent: impl Fn(u32) -> u32) -> Vec<u32> {
    let mut nodes = Vec::new();
    let mut n = end;
    while n != NO_PARENT && nodes.len() <= limit {
        nodes.push(n);
        n = parent(n);
    }
    nodes.reverse();
    nodes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn follows_links_to_the_root_and_stops_on_a_cycle() {
        let parent = [NO_PARENT, 0, 1, 1];
        assert_eq!(trace(3, 4, |n| parent[n as usize]), vec![0, 1, 3]);
        assert_eq!(trace(0, 4, |n| parent[n as usize]), vec![0]);
        let cycle = [1, 0];
        assert_eq!(trace(0, 2, |n| cycle[n as usize]).len(), 3);
    }
}

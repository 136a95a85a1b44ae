//! The local-tangent rule: whether a path turning at a corner wraps around the corner's own
//! obstacle cell (LTA*'s successor pruning, used only by its first, inexact pass).

fn cross(a: (f64, f64), b: (f64, f64)) -> f64 {
    a.0 * b.1 - a.1 * b.0
}

/// Slack in the turn test, in favour of keeping a successor: pruning too little only costs
/// time, pruning too much would cost optimality.
const SLACK: f64 = 1e-9;

/// Whether a path arriving at a corner with direction `a` and leaving with direction `b`
/// wraps around the corner's obstacle cell (centred at offset `m`, closed unit square): the
/// square meets the wedge of the turn, between `−a` and `b`. A straight continuation is
/// allowed (the corner is then superfluous, and removed from the final path).
pub(crate) fn turn_is_supported(a: (f64, f64), b: (f64, f64), m: (f64, f64)) -> bool {
    let turn = cross(a, b);
    let scale = (a.0.abs() + a.1.abs()) * (b.0.abs() + b.1.abs());
    if turn.abs() <= SLACK * scale {
        return true;
    }
    let s = turn.signum();
    let in_wedge = |v: (f64, f64)| {
        s * cross(a, v) >= -SLACK * (a.0.abs() + a.1.abs())
            && s * cross(b, v) >= -SLACK * (b.0.abs() + b.1.abs())
    };
    let corners = [
        (m.0 - 0.5, m.1 - 0.5),
        (m.0 - 0.5, m.1 + 0.5),
        (m.0 + 0.5, m.1 - 0.5),
        (m.0 + 0.5, m.1 + 0.5),
    ];
    if corners.iter().any(|&v| in_wedge(v)) {
        return true;
    }
    // No square corner in the wedge: they meet only if a wedge ray crosses the square.
    ray_meets_square(b, m) || ray_meets_square((-a.0, -a.1), m)
}

/// Whether the ray `t·d`, `t ≥ 0`, meets the closed unit square centred at `m` (slab test).
fn ray_meets_square(d: (f64, f64), m: (f64, f64)) -> bool {
    let (mut lo, mut hi) = (0.0f64, f64::INFINITY);
    for (di, mi) in [(d.0, m.0), (d.1, m.1)] {
        let (a, b) = (mi - 0.5 - SLACK, mi + 0.5 + SLACK);
        if di == 0.0 {
            if !(a..=b).contains(&0.0) {
                return false;
            }
        } else {
            let (t0, t1) = ((a / di).min(b / di), (a / di).max(b / di));
            lo = lo.max(t0);
            hi = hi.min(t1);
        }
    }
    lo <= hi
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_turn_around_the_obstacle_is_supported_and_one_away_from_it_is_not() {
        // Corner at the origin, obstacle cell up-left (offset (−1, −1)).
        let m = (-1.0, -1.0);
        // Arriving along +x, leaving along −y: the wedge between −a = (−1, 0) and
        // b = (0, −1) holds the square.
        assert!(turn_is_supported((1.0, 0.0), (0.0, -1.0), m));
        // Leaving along +y instead: the wedge is the other quadrant.
        assert!(!turn_is_supported((1.0, 0.0), (0.0, 1.0), m));
        // Straight on: always allowed.
        assert!(turn_is_supported((1.0, 0.0), (2.0, 0.0), m));
    }
}

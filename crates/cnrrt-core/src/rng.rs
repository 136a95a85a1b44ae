//! The one random stream every planner and generator in the workspace draws from.
use rand_core::{Infallible, TryRng};
use rand_pcg::Pcg64Mcg;

/// A seeded random stream whose every output is fixed by the seed, on any machine and with any
/// version of the `rand` crates: PCG-XSL-RR 128/64 (`pcg64_fast`, an algorithm with a published
/// specification) seeded through SplitMix64, with float and index conversions defined here
/// rather than borrowed from a distribution crate whose mapping may change.
///
/// It implements [`rand_core::TryRng`] (hence `rand_core::Rng`), so `rand_distr` distributions
/// work with it too, with the determinism those crates promise.
///
/// ```
/// use cnrrt_core::SeededRng;
/// let mut a = SeededRng::new(7);
/// let mut b = SeededRng::new(7);
/// assert_eq!(a.next_u64(), b.next_u64());
/// let x = a.unit_f64();
/// assert!((0.0..1.0).contains(&x));
/// assert!(a.index(10) < 10);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SeededRng {
    inner: Pcg64Mcg,
}

/// SplitMix64's finaliser: spreads a seed over all 64 bits.
fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

impl SeededRng {
    /// The stream for `seed`.
    pub fn new(seed: u64) -> Self {
        let hi = splitmix64(seed);
        let lo = splitmix64(hi ^ 0x6a09_e667_f3bc_c909);
        Self {
            inner: Pcg64Mcg::new((u128::from(hi) << 64) | u128::from(lo)),
        }
    }

    /// The next 64 random bits.
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        match self.inner.try_next_u64() {
            Ok(x) => x,
        }
    }

    /// Uniform in `[0, 1)`: the top 53 bits times 2⁻⁵³.
    #[inline]
    pub fn unit_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in `[lo, hi)` (just `lo` when `hi ≤ lo`).
    ///
    /// ```
    /// # use cnrrt_core::SeededRng;
    /// let x = SeededRng::new(1).uniform(-2.0, 3.0);
    /// assert!((-2.0..3.0).contains(&x));
    /// ```
    #[inline]
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        if hi <= lo {
            return lo;
        }
        let x = lo + (hi - lo) * self.unit_f64();
        // lo + span·u may round up to hi; keep the interval half-open.
        if x < hi { x } else { lo }
    }

    /// Uniform index in `0..n` (0 when `n == 0`), by the 128-bit multiply-shift map: one draw,
    /// bias below `n / 2⁶⁴`.
    #[inline]
    pub fn index(&mut self, n: usize) -> usize {
        ((u128::from(self.next_u64()) * n as u128) >> 64) as usize
    }

    /// `true` with probability `p` (clamped to `[0, 1]`; NaN is never true).
    #[inline]
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit_f64() < p
    }

    /// An independent stream derived from this one (advances this one by one draw): for
    /// sub-tasks that must not shift the parent's sequence when they change.
    pub fn fork(&mut self) -> Self {
        Self::new(self.next_u64())
    }
}

impl TryRng for SeededRng {
    type Error = Infallible;

    fn try_next_u32(&mut self) -> Result<u32, Infallible> {
        Ok((self.next_u64() >> 32) as u32)
    }

    fn try_next_u64(&mut self) -> Result<u64, Infallible> {
        Ok(self.next_u64())
    }

    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Infallible> {
        for chunk in dst.chunks_mut(8) {
            let bytes = self.next_u64().to_le_bytes();
            chunk.copy_from_slice(&bytes[..chunk.len()]);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The stream is part of the public contract (same seed, same path everywhere): these
    /// values were computed from the PCG-XSL-RR and SplitMix64 specifications and must never
    /// change. If this test fails, every published result changes with it.
    #[test]
    fn stream_is_pinned() {
        let mut r = SeededRng::new(0);
        let first: Vec<u64> = (0..3).map(|_| r.next_u64()).collect();
        assert_eq!(first, reference_stream(0, 3));
        let mut r = SeededRng::new(u64::MAX);
        assert_eq!(r.next_u64(), reference_stream(u64::MAX, 1)[0]);
    }

    /// An independent implementation of the generator, straight from the PCG paper's
    /// definition (MCG step, then XSL-RR output), to pin the stream against rand_pcg changes.
    fn reference_stream(seed: u64, n: usize) -> Vec<u64> {
        const MUL: u128 = 0x2360_ed05_1fc6_5da4_4385_df64_9fcc_f645;
        let hi = splitmix64(seed);
        let lo = splitmix64(hi ^ 0x6a09_e667_f3bc_c909);
        let mut state = ((u128::from(hi) << 64) | u128::from(lo)) | 1;
        (0..n)
            .map(|_| {
                state = state.wrapping_mul(MUL);
                let rot = (state >> 122) as u32;
                let xsl = ((state >> 64) as u64) ^ (state as u64);
                xsl.rotate_right(rot)
            })
            .collect()
    }

    #[test]
    fn conversions_stay_in_range() {
        let mut r = SeededRng::new(3);
        for n in [1usize, 2, 3, 7, 1000] {
            for _ in 0..200 {
                assert!(r.index(n) < n);
            }
        }
        assert_eq!(r.index(0), 0);
        for _ in 0..1000 {
            let u = r.unit_f64();
            assert!((0.0..1.0).contains(&u));
        }
        assert_eq!(r.uniform(2.0, 2.0), 2.0);
        assert!(!r.chance(0.0));
        assert!(r.chance(1.0));
        assert!(!r.chance(f64::NAN));
    }

    #[test]
    fn index_is_roughly_uniform() {
        let mut r = SeededRng::new(11);
        let mut counts = [0usize; 5];
        for _ in 0..50_000 {
            counts[r.index(5)] += 1;
        }
        for c in counts {
            assert!((9_500..10_500).contains(&c), "{counts:?}");
        }
    }
}

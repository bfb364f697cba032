//! A small deterministic pseudo-random generator (SplitMix64, Steele et al.
//! 2014), the one generator of the project: the numeric IK's restarts, the
//! code generator's sampled states, and reproducible states for tests,
//! benchmarks and simulated noise.

/// SplitMix64: 64 bits of state, full period, good enough for sampling.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator from a seed.
    pub const fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// An array of uniform values in `[lo, hi)`.
    pub fn array<const N: usize>(&mut self, lo: f64, hi: f64) -> [f64; N] {
        core::array::from_fn(|_| self.uniform(lo, hi))
    }

    /// A configuration within `limits`, each bound clipped to `[-cap, cap]`
    /// (joints without limits, or with very wide ones, sample `[-cap, cap]`).
    pub fn within<const N: usize>(&mut self, limits: &[[f64; 2]; N], cap: f64) -> [f64; N] {
        core::array::from_fn(|i| self.uniform(limits[i][0].max(-cap), limits[i][1].min(cap)))
    }
}

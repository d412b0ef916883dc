//! A tiny deterministic random source (SplitMix64) for the synthetic population.
//!
//! SplitMix64 (Steele, Lea & Flood 2014) is a 64-bit counter hashed by a fixed mixer; it has no
//! state beyond one `u64`, so a seed fully determines every draw on every platform.

/// SplitMix64 generator. Invariant: the same seed yields the same sequence, everywhere.
#[derive(Clone, Debug)]
pub(crate) struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator seeded with `seed`.
    pub(crate) fn new(seed: u64) -> Self {
        SplitMix64 { state: seed }
    }

    /// The next 64 random bits.
    pub(crate) fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        mix(self.state)
    }

    /// A uniform draw in `[0, 1)` with 53 random bits.
    pub(crate) fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A standard normal draw (Box–Muller), truncated to `[-limit, limit]` by rejection
    /// (clamped after 64 rejections, which practically never happens for `limit ≥ 1`).
    pub(crate) fn normal(&mut self, limit: f64) -> f64 {
        let mut z = 0.0;
        for _ in 0..64 {
            let u1 = 1.0 - self.uniform(); // (0, 1]
            let u2 = self.uniform();
            z = (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
            if z.abs() <= limit {
                return z;
            }
        }
        z.clamp(-limit, limit)
    }
}

/// The SplitMix64 output mixer: a bijection on `u64`, used also to derive sub-seeds.
pub(crate) fn mix(x: u64) -> u64 {
    let mut z = x;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix_matches_reference_values() {
        // Reference outputs of SplitMix64 seeded with 0 (Vigna's splitmix64.c).
        let mut r = SplitMix64::new(0);
        assert_eq!(r.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(r.next_u64(), 0x6E78_9E6A_A1B9_65F4);
    }

    #[test]
    fn normal_draws_have_unit_moments_and_respect_the_limit() {
        let mut r = SplitMix64::new(42);
        let n = 20_000;
        let z: Vec<f64> = (0..n).map(|_| r.normal(3.0)).collect();
        let mean = z.iter().sum::<f64>() / n as f64;
        let var = z.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 0.03, "mean {mean}");
        assert!((var - 0.973).abs() < 0.04, "var {var}"); // variance of N(0,1) truncated at ±3
        assert!(z.iter().all(|v| v.abs() <= 3.0));
    }
}

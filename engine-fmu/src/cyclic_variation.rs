//! Cycle-to-cycle variation, paper 2.2.6: standard normal numbers by the Marsaglia polar method
//! from a seeded uniform generator (PCG), applied per cycle to each cylinder's injected mass
//! and trapped charge.

use rand_core::Rng;
use rand_pcg::Pcg64Mcg;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct MarsagliaPolar {
    uniform: Pcg64Mcg,
    /// The second number of the last pair, not yet used.
    spare: Option<f64>,
}

impl MarsagliaPolar {
    pub fn new(seed: i32) -> Self {
        MarsagliaPolar { uniform: Pcg64Mcg::new(0x2360_ed05_1fc6_5da4_4385_df64_9fcc_f645 ^ (seed as u32 as u128)), spare: None }
    }

    /// U(0, 1) from the top 53 bits.
    fn uniform(&mut self) -> f64 {
        (self.uniform.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// One standard normal number.
    pub fn next(&mut self) -> f64 {
        if let Some(x) = self.spare.take() {
            return x;
        }
        loop {
            // (1) two U(0,1); (2) V = 2U − 1, S = V1² + V2²; (3) reject S ≥ 1 (and S = 0)
            let v1 = 2.0 * self.uniform() - 1.0;
            let v2 = 2.0 * self.uniform() - 1.0;
            let s = v1 * v1 + v2 * v2;
            if s > 0.0 && s < 1.0 {
                let y = (-2.0 * s.ln() / s).sqrt();
                self.spare = Some(v2 * y);
                return v1 * y;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_are_standard_normal() {
        let mut g = MarsagliaPolar::new(7);
        let n = 100_000;
        let draws: Vec<f64> = (0..n).map(|_| g.next()).collect();
        let mean = draws.iter().sum::<f64>() / n as f64;
        let variance = draws.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        // standard errors: mean 1/sqrt(n) = 0.0032, variance sqrt(2/n) = 0.0045; bounds at ~4 sigma
        assert!(mean.abs() < 0.013, "mean {mean}");
        assert!((variance - 1.0).abs() < 0.018, "variance {variance}");
        let within_one = draws.iter().filter(|x| x.abs() < 1.0).count() as f64 / n as f64;
        assert!((within_one - 0.6827).abs() < 0.006, "{within_one}");
    }

    #[test]
    fn a_seed_gives_one_sequence() {
        let a: Vec<f64> = { let mut g = MarsagliaPolar::new(3); (0..100).map(|_| g.next()).collect() };
        let b: Vec<f64> = { let mut g = MarsagliaPolar::new(3); (0..100).map(|_| g.next()).collect() };
        let c: Vec<f64> = { let mut g = MarsagliaPolar::new(4); (0..100).map(|_| g.next()).collect() };
        assert_eq!(a, b);
        assert_ne!(a, c);
    }
}

//! The crank speed's low half orders (paper 3.1's instantaneous speed; the order analysis of
//! Taraza, "Accuracy limits of IMEP determination from crankshaft speed measurements", SAE
//! 2002-01-0331): the Fourier coefficients of the relative tooth speed ω/ω̄ − 1 over the cycle's
//! crank angle θ (0..4π) at cycle orders m = 1, 3, 5, 7, 9, i.e. the half orders 0.5 .. 4.5 per
//! revolution. A pattern across the 20 cylinders shows at the cycle orders 1..10 (their DFT in
//! firing order); the integer orders per revolution also carry the toothed ring's pitch errors,
//! which repeat every revolution and so never reach the half orders: those ten real components
//! are what the ring tells about the cylinders without learning its teeth.
//!
//! The coefficient ∮ δ e^(−imθ/2) dθ / ∮ dθ is summed by the trapezoidal rule in angle over the
//! samples at the communication points, ω̄ the sliding 720° mean (so a slow drift of the speed
//! leaves a constant, not a half order). Sums close in blocks of whole cycles; the spread of the
//! block means gives each coefficient's noise (cyclic variation, jitter) for the estimator.

use serde::{Deserialize, Serialize};

use crate::cycle_speed::CycleSpeed;

const CYCLE: f64 = 4.0 * std::f64::consts::PI;
/// Cycle orders analysed (half orders m/2 per revolution).
pub const ORDERS: [u32; 5] = [1, 3, 5, 7, 9];
/// Real components: the cosine and sine part of each order.
pub const COMPONENTS: usize = 2 * ORDERS.len();
/// Crank angle of one block: 8 cycles (0.64 s at rated speed).
const BLOCK_ANGLE: f64 = 8.0 * CYCLE;
/// Fewest blocks for a mean and its noise.
const MIN_BLOCKS: u32 = 3;

/// The mean coefficients over an interval and the variance of each mean.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OrderMeans {
    /// per order: cosine part, then sine part (the coefficient's real and imaginary part)
    pub mean: [f64; COMPONENTS],
    pub variance: [f64; COMPONENTS],
    pub blocks: u32,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CrankOrders {
    cycle: CycleSpeed,
    /// last sample: cycle angle and the relative deviation's terms at each component
    last: Option<(f64, [f64; COMPONENTS])>,
    block: [f64; COMPONENTS],
    block_angle: f64,
    sum: [f64; COMPONENTS],
    sum_squares: [f64; COMPONENTS],
    blocks: u32,
}

impl Default for CrankOrders {
    fn default() -> Self {
        CrankOrders {
            cycle: CycleSpeed::default(),
            last: None,
            block: [0.0; COMPONENTS],
            block_angle: 0.0,
            sum: [0.0; COMPONENTS],
            sum_squares: [0.0; COMPONENTS],
            blocks: 0,
        }
    }
}

/// δ·e^(−imθ/2) of every analysed order as (cos, sin) pairs: δ cos(mθ/2), −δ sin(mθ/2).
fn terms(angle: f64, deviation: f64) -> [f64; COMPONENTS] {
    let (sin, cos) = (0.5 * angle).sin_cos();
    // e^(−iθ/2) raised to m by complex products (one sin_cos per sample)
    let (mut re, mut im) = (cos, -sin);
    let square = (cos * cos - sin * sin, -2.0 * sin * cos);
    let mut out = [0.0; COMPONENTS];
    for (i, _) in ORDERS.iter().enumerate() {
        out[2 * i] = deviation * re;
        out[2 * i + 1] = deviation * im;
        (re, im) = (re * square.0 - im * square.1, re * square.1 + im * square.0);
    }
    out
}

impl CrankOrders {
    /// Takes the angle clock `crank_angle` (rad, [0, 4π)) and the tooth speed at `time`.
    pub fn sample(&mut self, time: f64, crank_angle: f64, tooth_speed: f64) {
        let mean = self.cycle.sample(time, crank_angle, tooth_speed);
        if !(mean > 1.0 && tooth_speed > 1.0 && crank_angle.is_finite()) {
            self.last = None;
            return;
        }
        let now = terms(crank_angle, tooth_speed / mean - 1.0);
        if let Some((last_angle, last)) = self.last {
            let step = (crank_angle - last_angle).rem_euclid(CYCLE);
            if step < 0.5 * CYCLE {
                for i in 0..COMPONENTS {
                    self.block[i] += 0.5 * (last[i] + now[i]) * step;
                }
                self.block_angle += step;
            }
        }
        self.last = Some((crank_angle, now));
        if self.block_angle >= BLOCK_ANGLE {
            for i in 0..COMPONENTS {
                let m = self.block[i] / self.block_angle;
                self.sum[i] += m;
                self.sum_squares[i] += m * m;
            }
            self.blocks += 1;
            self.block = [0.0; COMPONENTS];
            self.block_angle = 0.0;
        }
    }

    /// The means since the last call (None with fewer than three blocks) and a fresh start.
    pub fn take(&mut self) -> Option<OrderMeans> {
        let n = self.blocks;
        let out = (n >= MIN_BLOCKS).then(|| {
            let mean: [f64; COMPONENTS] = std::array::from_fn(|i| self.sum[i] / n as f64);
            let variance = std::array::from_fn(|i| {
                let spread = (self.sum_squares[i] / n as f64 - mean[i] * mean[i]).max(0.0) * n as f64 / (n - 1) as f64;
                spread / n as f64
            });
            OrderMeans { mean, variance, blocks: n }
        });
        self.restart();
        out
    }

    /// Drops the sums (the loop is held: a transient must not enter the next mean).
    pub fn restart(&mut self) {
        self.block = [0.0; COMPONENTS];
        self.block_angle = 0.0;
        self.sum = [0.0; COMPONENTS];
        self.sum_squares = [0.0; COMPONENTS];
        self.blocks = 0;
    }

    pub fn is_consistent(&self) -> bool {
        self.cycle.is_consistent()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A shaft whose speed carries a known 0.1 % half order 1.5 (m = 3) at a known phase, the
    /// firing order (m = 10) and a per-revolution ring pattern (integer orders): the m = 3
    /// coefficient comes out as a/2·e^(−iφ) (a cosine's share at +m), the other half orders
    /// near 0 — the ring's pattern does not leak into them.
    #[test]
    fn a_known_half_order_is_recovered_and_the_ring_stays_out() {
        for step in [1e-4, 1e-3] {
            let omega = 157.0;
            let (a, phase) = (1e-3, 0.7);
            let shape = |th: f64| {
                1.0 + a * (1.5 * th - phase).cos() + 0.004 * (5.0 * th).cos() + 0.003 * (7.0 * th + 0.3).sin()
            };
            let mut orders = CrankOrders::default();
            let mut angle = 0.0f64;
            for n in 0..40_000 {
                let t = n as f64 * step;
                angle += omega * shape(angle) * step;
                let ring = 1.0 + 0.005 * (angle.rem_euclid(2.0 * std::f64::consts::PI) * 60.0).floor().sin();
                orders.sample(t, angle.rem_euclid(CYCLE), omega * shape(angle) * ring);
                if n == 20_000 {
                    orders.take();
                }
            }
            let means = orders.take().expect("blocks");
            let (re, im) = (means.mean[2], means.mean[3]);
            // the angle turns at a varying rate, so the expected value is to first order
            let expected = (0.5 * a * phase.cos(), -0.5 * a * phase.sin());
            assert!((re - expected.0).abs() < 0.03 * a && (im - expected.1).abs() < 0.03 * a, "{step}: {re} {im}");
            for i in [0, 1, 4, 5, 6, 7, 8, 9] {
                assert!(means.mean[i].abs() < 0.03 * a, "{step}: component {i}: {}", means.mean[i]);
            }
            assert!(means.variance.iter().all(|&v| v.is_finite() && v >= 0.0));
        }
    }
}

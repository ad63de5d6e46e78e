//! The crank speed's low half orders (paper 3.1's instantaneous speed; the order analysis of
//! Taraza, "Accuracy limits of IMEP determination from crankshaft speed measurements", SAE
//! 2002-01-0331): the Fourier coefficients of the relative tooth speed ω/ω̄ − 1 over the cycle's
//! crank angle θ (0..4π) at cycle orders m = 1, 3, 5, 7, 9, i.e. the half orders 0.5 .. 4.5 per
//! revolution. A pattern across the 20 cylinders shows at the cycle orders 1..10 (their DFT in
//! firing order); the integer orders per revolution also carry the toothed ring's pitch errors,
//! which repeat every revolution and so never reach the half orders: those ten real components
//! are what the ring tells about the cylinders without learning its teeth.
//!
//! A tooth speed is the shaft's mean over the tooth behind the last edge, so each tooth enters
//! once, at that tooth's nominal angle, whenever a communication point reads it (at 1 ms and
//! rated speed every third tooth, the same teeth in both revolutions): what repeats every
//! revolution then cancels at the half orders exactly. Taken at the sample's own angle instead
//! (the trapezoidal rule over the communication points), a tooth's value moved with the sample's
//! time, which differs between the two revolutions, and the firing ripple's and the ring's
//! tooth-to-tooth steps (about 1 % each) leaked into the half orders: on balanced engines at 75 %
//! load the half orders differed from engine to engine by 0.7–6e-5 (order 4.5 most), by 0.2–0.6e-5
//! read by tooth (with the ring's spacing taken out of the speed, tooth_spacing.rs).
//! ω̄ is the sliding 720° mean (a slow drift of the speed leaves a constant, not a half order).
//! Sums close in blocks of whole cycles; the spread of the block means gives each coefficient's
//! noise (cyclic variation, jitter) for the estimator.

use serde::{Deserialize, Serialize};

use crate::cycle_speed::CycleSpeed;
use crate::synchronous_speed::{bin_of, PITCH};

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
    /// the last sample's angle clock and the tooth it read
    last: Option<(f64, usize)>,
    block: [f64; COMPONENTS],
    /// crank angle turned in the block (it closes after `BLOCK_ANGLE`)
    block_angle: f64,
    /// angle of the teeth read in the block
    block_teeth: f64,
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
            block_teeth: 0.0,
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
        let tooth = bin_of(crank_angle);
        let new_tooth = match self.last {
            Some((last_angle, last_tooth)) => {
                let step = (crank_angle - last_angle).rem_euclid(CYCLE);
                if step < 0.5 * CYCLE {
                    self.block_angle += step;
                }
                tooth != last_tooth
            }
            None => true,
        };
        self.last = Some((crank_angle, tooth));
        if new_tooth {
            let centre = ((tooth as f64 - 0.5) * PITCH).rem_euclid(CYCLE);
            let now = terms(centre, tooth_speed / mean - 1.0);
            for (sum, term) in self.block.iter_mut().zip(now) {
                *sum += term * PITCH;
            }
            self.block_teeth += PITCH;
        }
        if self.block_angle >= BLOCK_ANGLE && self.block_teeth > 0.0 {
            for i in 0..COMPONENTS {
                let m = self.block[i] / self.block_teeth;
                self.sum[i] += m;
                self.sum_squares[i] += m * m;
            }
            self.blocks += 1;
            self.block = [0.0; COMPONENTS];
            self.block_angle = 0.0;
            self.block_teeth = 0.0;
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
        self.block_teeth = 0.0;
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
    use crate::ring_shaft::RingShaft;
    use crate::synchronous_speed::{Learning, SynchronousSpeed};
    use crate::tooth_spacing::ToothSpacing;
    use std::f64::consts::PI;

    /// The shaft's speed over the mean, by crank angle: a 2 % firing ripple with its second
    /// harmonic, and 0.1 % at every half order 0.5 .. 19.5.
    fn shape(th: f64) -> f64 {
        let half: f64 = (0..20).map(|h| 1e-3 * ((h as f64 + 0.5) * th + h as f64).cos()).sum();
        1.0 + 0.02 * (10.0 * th).sin() + 0.01 * (20.0 * th).sin() + half
    }

    /// The half orders of `shape` read through a 120-tooth ring with edge errors of `edge_sd`
    /// rad (a fixed pseudo-random ring), sampled at 1 ms by an ECU angle clock that runs on from
    /// each edge at the last tooth speed, the tooth speed with the spacing the synchronous speed
    /// has learned taken out, at every `every`-th 0.1 ms step; the means over 20..60 s.
    fn read(edge_sd: f64, every: usize) -> OrderMeans {
        let mut shaft = RingShaft::new(edge_sd, 157.0, 1e-4, shape);
        let mut speed = SynchronousSpeed::default();
        let mut spacing = ToothSpacing::default();
        let mut orders = CrankOrders::default();
        for n in 0..600_000 {
            let (clock, tooth_speed) = shaft.advance();
            if n % every != every - 1 {
                continue;
            }
            if n % 100 == 99 {
                spacing.update(&speed);
            }
            orders.sample(shaft.time, clock, spacing.tooth_speed(clock, tooth_speed));
            speed.sample(shaft.time, clock, tooth_speed, Learning::Follow);
            if n == 200_000 {
                orders.take();
            }
        }
        orders.take().expect("blocks")
    }

    /// The shape's coefficients over the angle, the mean speed being the mean over time.
    fn truth() -> [f64; COMPONENTS] {
        let n = 200_000;
        let angle = |i: usize| (i as f64 + 0.5) / n as f64 * CYCLE;
        let time: f64 = (0..n).map(|i| 1.0 / shape(angle(i))).sum::<f64>() / n as f64;
        let mut out = [0.0; COMPONENTS];
        for i in 0..n {
            let terms = terms(angle(i), shape(angle(i)) * time - 1.0);
            out.iter_mut().zip(terms).for_each(|(o, t)| *o += t / n as f64);
        }
        out
    }

    /// Read by tooth at 1 ms (every third tooth) and at 0.1 ms (every tooth), the half orders of
    /// a shaft whose firing ripple moves its speed by about 1 % from tooth to tooth come out
    /// within 4 % of the true coefficients (the tooth's mean over time mixes ripple and half
    /// orders at second order: about 2 %), through an ideal ring and through one of 0.02° per
    /// edge; each sample's value taken at its own angle was off by 17 % at 1 ms. The ring moves
    /// the reading by less than 0.5 % of it.
    #[test]
    fn half_orders_read_by_tooth_keep_the_ripple_and_the_ring_out() {
        let truth = truth();
        let size = truth.iter().map(|x| x * x).sum::<f64>().sqrt();
        let off = |a: &OrderMeans, b: &[f64; COMPONENTS]| {
            (0..COMPONENTS).map(|i| (a.mean[i] - b[i]).powi(2)).sum::<f64>().sqrt() / size
        };
        for every in [10, 1] {
            let ideal = read(0.0, every);
            let ring = read(0.02 * PI / 180.0, every);
            let (ideal_off, ring_off, share) = (off(&ideal, &truth), off(&ring, &truth), off(&ring, &ideal.mean));
            println!(
                "every {every}: off the truth {ideal_off:.3} (ideal ring), {ring_off:.3}; the ring's share {share:.4}"
            );
            assert!(ideal_off < 0.04 && ring_off < 0.04 && share < 0.005, "{every}");
            assert!(ring.variance.iter().all(|&v| v.is_finite() && v >= 0.0));
        }
    }
}

//! The angle clock between two teeth, corrected for the spacing of the tooth behind it.
//!
//! Between edges the ECU's angle runs on from the last edge at the last tooth speed, the nominal
//! pitch P over the time the shaft took from the edge before. That time spans the ring's real
//! spacing there, P(1 + δᵢ) (pitch errors, about 1 % as built), so the angle a pressure sample is
//! binned at is off by δᵢ times its distance from the edge: up to 0.03° on a ring of 0.02°
//! per-edge error, a different pattern at each cylinder's combustion, which the pressure loop's
//! IMEP readings would carry as a fixed cylinder pattern.
//!
//! δᵢ is what the governor's synchronous speed has learned (each 3° bin's mean tooth speed over
//! the cycle-mean speed, less 1: −δᵢ plus the shaft's own speed pattern in that tooth). The ring
//! repeats every revolution: the two revolutions' bins are averaged, which cancels the half orders
//! of the cycle. What repeats every firing interval (12 teeth: the firing ripple, and the ring's
//! share at the firing orders) is the same at every cylinder's combustion and cannot be told from
//! the ripple, so it is left out. The rest of the shaft's pattern, at the integer orders between
//! the firing orders, stays in δᵢ: on a balanced engine a few 1e-4, against the ring's 0.9 % per
//! tooth. The edges' own position errors are not learned: with the communication points at the
//! same crank angles each cycle, the ECU sees only some of the teeth's spacings, and an edge's
//! position is the sum of all the spacings before it.

use serde::{Deserialize, Serialize};

use signals::cylinders::CYLINDERS;

use crate::synchronous_speed::{bin_of, SynchronousSpeed, PITCH, TEETH};

/// Teeth per firing interval (720°/20 = 36°: 12).
const FIRING_TEETH: usize = 2 * TEETH / CYLINDERS;

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ToothSpacing {
    /// δᵢ, the learned relative spacing error behind edge i (0 where not learned; a Vec: serde
    /// stops at 32)
    spacing_error: Vec<f64>,
}

impl Default for ToothSpacing {
    fn default() -> Self {
        ToothSpacing { spacing_error: vec![0.0; TEETH] }
    }
}

impl ToothSpacing {
    /// The spacing errors from what `speed` has learned (a tooth whose two bins are not both
    /// learned keeps 0).
    pub fn update(&mut self, speed: &SynchronousSpeed) {
        let folded = |i: usize| match (speed.learned_ratio(i), speed.learned_ratio(i + TEETH)) {
            (Some(a), Some(b)) => Some(0.5 * (a + b)),
            _ => None,
        };
        let mut class_sum = [0.0; FIRING_TEETH];
        let mut class_count = [0u32; FIRING_TEETH];
        for i in 0..TEETH {
            if let Some(r) = folded(i) {
                class_sum[i % FIRING_TEETH] += r;
                class_count[i % FIRING_TEETH] += 1;
            }
        }
        for i in 0..TEETH {
            let class = i % FIRING_TEETH;
            self.spacing_error[i] = match folded(i) {
                // the tooth speed reads low where the spacing is long
                Some(r) => -(r - class_sum[class] / class_count[class] as f64),
                None => 0.0,
            };
        }
    }

    /// `crank_angle` (the ECU's, rad in [0, 4π)) with its run from the last edge scaled by that
    /// tooth's spacing.
    #[inline]
    pub fn corrected(&self, crank_angle: f64) -> f64 {
        let edges = (crank_angle / PITCH).floor();
        let edge = edges * PITCH;
        let tooth = (edges as usize) % TEETH;
        edge + (crank_angle - edge) * (1.0 + self.spacing_error[tooth])
    }

    /// The tooth speed read at ECU angle `crank_angle` with the ring's spacing behind that tooth
    /// taken out: the tooth period spans P(1 + δᵢ), so the speed reads 1/(1 + δᵢ) of the shaft's.
    #[inline]
    pub fn tooth_speed(&self, crank_angle: f64, tooth_speed: f64) -> f64 {
        tooth_speed * (1.0 + self.spacing_error[bin_of(crank_angle) % TEETH])
    }

    pub fn is_consistent(&self) -> bool {
        self.spacing_error.len() == TEETH
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ring_shaft::RingShaft;
    use std::f64::consts::PI;

    /// A ring with known edge errors read at a steady speed with a firing ripple: the learned
    /// spacings recover the ring's (less their firing-periodic part), and the corrected angle of a
    /// sample 2° past an edge is off by that edge's own error only, not by the spacing behind it.
    #[test]
    fn the_learned_spacing_removes_the_interpolation_error() {
        // a pseudo-random ring of 0.02° rms; the shaft: a 0.3 % firing ripple (order 10 per
        // revolution) about ω
        let mut shaft = RingShaft::new(0.02 * PI / 180.0, 157.0, 1e-4, |theta: f64| 1.0 + 0.003 * (10.0 * theta).sin());
        let mut speed = SynchronousSpeed::default();
        let mut spacing = ToothSpacing::default();
        for _ in 0..400_000 {
            let (clock, tooth_speed) = shaft.advance();
            speed.sample(shaft.time, clock, tooth_speed, crate::synchronous_speed::Learning::Follow);
        }
        let e = &shaft.edge_error;
        spacing.update(&speed);
        // the truth less its firing-periodic part
        let truth: Vec<f64> = (0..TEETH).map(|i| (e[i] - e[(i + TEETH - 1) % TEETH]) / PITCH).collect();
        let class_mean = |c: usize| (c..TEETH).step_by(FIRING_TEETH).map(|i| truth[i]).sum::<f64>() / 10.0;
        let worst = (0..TEETH)
            .map(|i| (spacing.spacing_error[i] - (truth[i] - class_mean(i % FIRING_TEETH))).abs())
            .fold(0.0, f64::max);
        let scale = truth.iter().map(|x| x.abs()).fold(0.0, f64::max);
        // the bins' exponential means of a 1 % pattern sampled where the ripple moves it
        assert!(worst < 0.05 * scale, "{worst:e} against {scale:e}");
        // a sample 2° past edge i: the clock runs on at P/T over the spacing behind it; corrected,
        // it is off by the edge's own error and the firing-periodic share of the spacing only
        let run = 2.0 * PI / 180.0;
        let (mut before, mut after): (f64, f64) = (0.0, 0.0);
        for (i, spacing_truth) in truth.iter().enumerate() {
            let true_run = run * (1.0 + spacing_truth);
            let clock = i as f64 * PITCH + run;
            let expected = i as f64 * PITCH + run * (1.0 + spacing_truth - class_mean(i % FIRING_TEETH));
            before = before.max((clock - (i as f64 * PITCH + true_run)).abs());
            after = after.max((spacing.corrected(clock) - expected).abs());
        }
        assert!(after < 0.05 * before, "{after:e} against {before:e}");
        println!("spacing: worst {worst:.2e} of {scale:.2e}; angle {before:.2e} -> {after:.2e} rad");
    }
}

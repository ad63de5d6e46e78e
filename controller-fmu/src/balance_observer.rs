//! Strategy 1's observer of the engine's open-loop pattern: it refers every step's speed and
//! temperature measurements back to ratios 1 and averages them over the steps at one operating
//! point, so that the loop's own moves stop confusing the measures.
//!
//! A cylinder's fuel ratio moves both its work and its exhaust temperature, and not alike:
//! shortening an injection removes its latest-burning fuel, which heats the exhaust more per unit
//! of work than the rest. With q the ratios less their mean in force over an interval:
//! - work x = x₀ + η·q, η the work a unit ratio moves (`work_per_fuel_ratio`, the injection's
//!   marginal efficiency against the mean's, an engine-type calibration);
//! - temperatures t = x₀ + b + γ·q + c (b what the thermocouples read besides the work, c the
//!   level), γ the temperature a unit ratio moves, identified from the temperatures' response to
//!   the loop's own steps (least squares of their changes on the ratios' changes, from a prior of
//!   γ = η until the ratios have moved);
//! - speed d = A·(x₀ + η·q).
//!
//! So d − η·A·q and t − γ·q both observe the fixed x₀, and their means over the steps feed the
//! fusion (work_estimate.rs); the current pattern is x₀ + η·q. A change of the operating point
//! (fuel demand by more than a tenth) or of the shielded cylinders starts afresh.

use serde::{Deserialize, Serialize};
use signals::cylinders::CYLINDERS;

use crate::crank_orders::COMPONENTS;
use crate::speed_stage::{Components, SpeedObservation, Work};

/// Weight of γ's prior, in the units of Σ(Δq)² (a 0.5 % move of every cylinder).
const GAMMA_PRIOR_WEIGHT: f64 = CYLINDERS as f64 * 0.005 * 0.005;
/// Relative change of the fuel demand that starts the observer afresh.
const OPERATING_POINT_CHANGE: f64 = 0.1;

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct BalanceObserver {
    /// fuel demand where the observer started (0: not started)
    fuel: f64,
    steps: u32,
    speed_sum: [f64; COMPONENTS],
    temperature_sum: [f64; CYLINDERS],
    ratio_sum: [f64; CYLINDERS],
    readings: [u32; CYLINDERS],
    /// the last step's temperatures and ratio offsets (for γ), and which were used
    last: Option<([f64; CYLINDERS], [f64; CYLINDERS], [bool; CYLINDERS])>,
    gamma_numerator: f64,
    gamma_denominator: f64,
}

/// The open-loop-referred means the fusion takes.
#[derive(Debug, Clone)]
pub struct OpenLoopMeans {
    pub speed: SpeedObservation,
    /// the mean temperature of each cylinder referred to ratio 1 (used where read)
    pub temperature: [f64; CYLINDERS],
    pub used: [bool; CYLINDERS],
    pub gamma: f64,
}

impl BalanceObserver {
    /// Starts afresh where the operating point moved since the start.
    pub fn follow(&mut self, fuel: f64) {
        if self.fuel <= 0.0 || (fuel / self.fuel - 1.0).abs() > OPERATING_POINT_CHANGE {
            *self = BalanceObserver { fuel, ..BalanceObserver::default() };
        }
    }

    pub fn restart(&mut self) {
        *self = BalanceObserver::default();
    }

    pub fn gamma(&self, eta: f64) -> f64 {
        (self.gamma_numerator + GAMMA_PRIOR_WEIGHT * eta) / (self.gamma_denominator + GAMMA_PRIOR_WEIGHT)
    }

    /// Adds one step's measurements: the speed stage's observation over the interval, each
    /// temperature (relative, `used` where valid) and the ratio offsets `q` in force over it;
    /// returns the means referred to ratios 1.
    pub fn add(
        &mut self,
        obs: &SpeedObservation,
        temperature: &[f64; CYLINDERS],
        used: &[bool; CYLINDERS],
        q: &[f64; CYLINDERS],
        eta: f64,
    ) -> OpenLoopMeans {
        if let Some((t_last, q_last, used_last)) = &self.last {
            for k in (0..CYLINDERS).filter(|&k| used[k] && used_last[k]) {
                let (dq, dt) = (q[k] - q_last[k], temperature[k] - t_last[k]);
                self.gamma_numerator += dq * dt;
                self.gamma_denominator += dq * dq;
            }
        }
        self.last = Some((*temperature, *q, *used));
        let moved = obs.signature * Work::from_column_slice(q) * eta;
        for r in 0..COMPONENTS {
            self.speed_sum[r] += obs.deviation[r] - moved[r];
        }
        for k in (0..CYLINDERS).filter(|&k| used[k]) {
            self.temperature_sum[k] += temperature[k];
            self.ratio_sum[k] += q[k];
            self.readings[k] += 1;
        }
        self.steps += 1;
        let gamma = self.gamma(eta);
        let n = self.steps as f64;
        let mut speed = obs.clone();
        speed.deviation = Components::from_fn(|r, _| self.speed_sum[r] / n);
        // the engine's own part of the speed noise does not average out: the covariance stays
        // the one of a single interval
        let means = std::array::from_fn(|k| {
            let m = self.readings[k].max(1) as f64;
            (self.temperature_sum[k] - gamma * self.ratio_sum[k]) / m
        });
        let read: [bool; CYLINDERS] = std::array::from_fn(|k| used[k] && self.readings[k] > 0);
        OpenLoopMeans { speed, temperature: means, used: read, gamma }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::speed_stage::{Covariance, Signature};

    /// Temperatures that move 1.5 times as much as the work per unit ratio: after two steps
    /// the observer has γ (less its prior's pull: (γ·D + W·η)/(D + W) for moves D = Σ(Δq)²)
    /// and refers every reading back to the same open-loop pattern.
    #[test]
    fn the_loop_s_own_moves_are_taken_out() {
        let eta = 0.9;
        let gamma_true = 1.35;
        let x0: [f64; CYLINDERS] = std::array::from_fn(|k| 0.03 * ((k as f64) * 0.7).sin());
        let a = Signature::from_fn(|r, k| 1e-3 * ((r + 1) as f64 * k as f64 * 0.3).cos());
        let mut observer = BalanceObserver::default();
        observer.follow(1e-3);
        let mut last = None;
        let mut moves = 0.0;
        let mut q_sum = [0.0; CYLINDERS];
        for step in 0..3 {
            let q: [f64; CYLINDERS] = std::array::from_fn(|k| -0.7 * step as f64 * x0[k]);
            if step > 0 {
                moves += x0.iter().map(|x| (0.7 * x) * (0.7 * x)).sum::<f64>();
            }
            for k in 0..CYLINDERS {
                q_sum[k] += q[k];
            }
            let x = Work::from_fn(|k, _| x0[k] + eta * q[k]);
            let obs = SpeedObservation {
                signature: a,
                deviation: a * x,
                covariance: Covariance::identity() * 1e-12,
                signature_noise: Components::zeros(),
            };
            let t: [f64; CYLINDERS] = std::array::from_fn(|k| x0[k] + gamma_true * q[k] + 0.2);
            last = Some(observer.add(&obs, &t, &[true; CYLINDERS], &q, eta));
        }
        let means = last.expect("steps");
        let expected = (gamma_true * moves + GAMMA_PRIOR_WEIGHT * eta) / (moves + GAMMA_PRIOR_WEIGHT);
        assert!((means.gamma - expected).abs() < 1e-12, "{} vs {expected}", means.gamma);
        assert!((means.gamma - gamma_true).abs() < 0.15 * (gamma_true - eta), "{}", means.gamma);
        for k in 0..CYLINDERS {
            let left = (gamma_true - means.gamma) * q_sum[k] / 3.0;
            assert!((means.temperature[k] - 0.2 - x0[k] - left).abs() < 1e-12, "{k}: {}", means.temperature[k]);
        }
        let seen = a * Work::from_column_slice(&x0);
        assert!((means.speed.deviation - seen).norm() < 1e-9 * seen.norm().max(1.0));
        // a new operating point starts afresh
        observer.follow(1.2e-3);
        assert_eq!(observer.steps, 0);
    }
}

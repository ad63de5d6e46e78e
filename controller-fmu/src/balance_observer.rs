//! Strategy 1's observer of the engine's open-loop pattern: it refers every step's speed and
//! temperature measurements back to ratios 1 and averages them over the steps at one operating
//! point, so that the loop's own moves stop confusing the measures.
//!
//! A cylinder's fuel ratio moves both its work and its exhaust temperature, and not alike:
//! shortening an injection removes its latest-burning fuel, which heats the exhaust more per unit
//! of work than the rest. With q the ratios less their mean in force over an interval:
//! - work x = x₀ + η·q, η the work a unit ratio moves (the injection's marginal efficiency
//!   against the mean's);
//! - temperatures t = x₀ + b + γ·q + c (b what the thermocouples read besides the work, c the
//!   level), γ the temperature a unit ratio moves;
//! - speed d = A·(x₀ + η·q).
//!
//! Both η and γ are identified from the loop's own steps, by least squares of the measurements'
//! changes from one interval to the next on the ratios' changes: η from the speed's (Δd on A·Δq,
//! weighted by the noise new in each interval; the engine's fixed half orders cancel), γ from
//! the temperatures'. Each starts from a prior (η: `work_per_fuel_ratio`, an engine-type
//! estimate; γ: η) until the ratios have moved. So d − η·A·q and t − γ·q both observe the fixed
//! x₀, and their means over the steps feed the fusion (work_estimate.rs); the current pattern is
//! x₀ + η·q. A change of the operating point (fuel demand by more than a tenth) or of the
//! shielded cylinders starts afresh.

use serde::{Deserialize, Serialize};
use signals::cylinders::CYLINDERS;

use crate::crank_orders::COMPONENTS;
use crate::speed_stage::{Components, SpeedObservation, Work};

/// Weight of γ's prior, in the units of Σ(Δq)² (a 0.5 % move of every cylinder).
const GAMMA_PRIOR_WEIGHT: f64 = CYLINDERS as f64 * 0.005 * 0.005;
/// Weight of η's prior: the inverse of its variance, a standard deviation of 0.2 (the speed's
/// information on η is in the same units: Σ (A·Δq)ᵀ V⁻¹ (A·Δq)).
const ETA_PRIOR_WEIGHT: f64 = 1.0 / (0.2 * 0.2);
/// The range η's estimate is held to: a longer injection always adds work, never more than its
/// share of the mean's.
const ETA_RANGE: (f64, f64) = (0.5, 1.1);
/// Interval-to-interval changes after which their own excess scatter, not the calibration's
/// bound, is the wander (two changes: four degrees of freedom per order). The bound is the
/// calibration's run-to-run spread, up to some 600 times the block variance, and a prior of
/// that size outweighs the few changes of a run.
const WANDER_CHANGES: u32 = 2;
/// Relative change of the fuel demand that starts the observer afresh.
const OPERATING_POINT_CHANGE: f64 = 0.1;

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct BalanceObserver {
    /// fuel demand where the observer started (0: not started)
    fuel: f64,
    steps: u32,
    speed_sum: [f64; COMPONENTS],
    /// Σ A·q over the steps: the speed the loop's own moves make per unit η
    moved_sum: [f64; COMPONENTS],
    temperature_sum: [f64; CYLINDERS],
    ratio_sum: [f64; CYLINDERS],
    readings: [u32; CYLINDERS],
    /// the last step's measurements and ratio offsets (for η and γ)
    last: Option<LastStep>,
    gamma_numerator: f64,
    gamma_denominator: f64,
    eta_numerator: f64,
    eta_denominator: f64,
    /// Σ over the interval-to-interval changes of each order's excess scatter (squared residual
    /// of the change less its blocks' variance, cosine and sine pooled)
    wander_excess: [f64; COMPONENTS],
}

#[derive(Debug, Clone, Serialize, Deserialize)]
struct LastStep {
    temperature: [f64; CYLINDERS],
    used: [bool; CYLINDERS],
    ratio: [f64; CYLINDERS],
    speed: [f64; COMPONENTS],
    block_noise: [f64; COMPONENTS],
}

/// The open-loop-referred means the fusion takes.
#[derive(Debug, Clone)]
pub struct OpenLoopMeans {
    pub speed: SpeedObservation,
    /// the mean temperature of each cylinder referred to ratio 1 (used where read)
    pub temperature: [f64; CYLINDERS],
    pub used: [bool; CYLINDERS],
    pub gamma: f64,
    pub eta: f64,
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

    pub fn eta(&self, prior: f64) -> f64 {
        let eta = (self.eta_numerator + ETA_PRIOR_WEIGHT * prior) / (self.eta_denominator + ETA_PRIOR_WEIGHT);
        eta.clamp(ETA_RANGE.0, ETA_RANGE.1)
    }

    /// The wander an interval-to-interval change of component `r` carries beyond its blocks'
    /// scatter: the calibration's bound `bound` until `WANDER_CHANGES` changes are in, then the
    /// changes' own mean excess scatter.
    fn wander(&self, r: usize, bound: f64) -> f64 {
        // every step after the first added a change
        let changes = self.steps.saturating_sub(1);
        if changes < WANDER_CHANGES {
            bound
        } else {
            (self.wander_excess[r] / (2.0 * changes as f64)).clamp(0.0, bound)
        }
    }

    /// Adds one step's changes to the least squares of η (speed) and γ (temperatures). Only the
    /// speed's new noise enters a change (its blocks' scatter and the wander): what is fixed over
    /// the run cancels, and weighting the changes by the calibration's spread as well made the
    /// speed's information on η some 60 times too small, so that η stayed at its prior.
    fn learn(
        &mut self,
        obs: &SpeedObservation,
        temperature: &[f64; CYLINDERS],
        used: &[bool; CYLINDERS],
        q: &[f64; CYLINDERS],
        eta: f64,
    ) {
        if let Some(last) = &self.last {
            for k in (0..CYLINDERS).filter(|&k| used[k] && last.used[k]) {
                let (dq, dt) = (q[k] - last.ratio[k], temperature[k] - last.temperature[k]);
                self.gamma_numerator += dq * dt;
                self.gamma_denominator += dq * dq;
            }
            let dq = Work::from_fn(|k, _| q[k] - last.ratio[k]);
            let a = obs.signature * dq;
            // the signature's own error on the step's work pattern, η·Δq
            let moved = eta * eta * dq.norm_squared();
            let mut excess = [0.0; COMPONENTS];
            for r in 0..COMPONENTS {
                let blocks = obs.block_noise[r] + last.block_noise[r];
                let change = obs.deviation[r] - last.speed[r];
                let weight = 1.0 / (blocks + self.wander(r, obs.wander[r]) + obs.signature_noise[r] * moved);
                self.eta_numerator += a[r] * weight * change;
                self.eta_denominator += a[r] * weight * a[r];
                excess[r] = (change - eta * a[r]).powi(2) - blocks - obs.signature_noise[r] * moved;
            }
            // an order's cosine and sine part share their wander
            for r in (0..COMPONENTS).step_by(2) {
                let pooled = 0.5 * (excess[r] + excess[r + 1]);
                self.wander_excess[r] += 2.0 * pooled;
                self.wander_excess[r + 1] += 2.0 * pooled;
            }
        }
        self.last = Some(LastStep {
            temperature: *temperature,
            used: *used,
            ratio: *q,
            speed: std::array::from_fn(|r| obs.deviation[r]),
            block_noise: std::array::from_fn(|r| obs.block_noise[r]),
        });
    }

    /// Adds one step's measurements: the speed stage's observation over the interval, each
    /// temperature (relative, `used` where valid) and the ratio offsets `q` in force over it;
    /// returns the means referred to ratios 1, with η (from its prior `eta_prior`) and γ.
    pub fn add(
        &mut self,
        obs: &SpeedObservation,
        temperature: &[f64; CYLINDERS],
        used: &[bool; CYLINDERS],
        q: &[f64; CYLINDERS],
        eta_prior: f64,
    ) -> OpenLoopMeans {
        self.learn(obs, temperature, used, q, self.eta(eta_prior));
        let moved = obs.signature * Work::from_column_slice(q);
        for r in 0..COMPONENTS {
            self.speed_sum[r] += obs.deviation[r];
            self.moved_sum[r] += moved[r];
        }
        for k in (0..CYLINDERS).filter(|&k| used[k]) {
            self.temperature_sum[k] += temperature[k];
            self.ratio_sum[k] += q[k];
            self.readings[k] += 1;
        }
        self.steps += 1;
        let eta = self.eta(eta_prior);
        let gamma = self.gamma(eta);
        let n = self.steps as f64;
        let mut speed = obs.clone();
        speed.deviation = Components::from_fn(|r, _| (self.speed_sum[r] - eta * self.moved_sum[r]) / n);
        // the engine's own part of the speed noise does not average out: the covariance stays
        // the one of a single interval
        let means = std::array::from_fn(|k| {
            let m = self.readings[k].max(1) as f64;
            (self.temperature_sum[k] - gamma * self.ratio_sum[k]) / m
        });
        let read: [bool; CYLINDERS] = std::array::from_fn(|k| used[k] && self.readings[k] > 0);
        OpenLoopMeans { speed, temperature: means, used: read, gamma, eta }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::speed_stage::{Covariance, Signature};

    struct Steps {
        means: OpenLoopMeans,
        /// Σ(Δq)² and Σ (A·Δq)ᵀV⁻¹(A·Δq) over the steps, and Σq per cylinder
        moves: f64,
        information: f64,
        q_sum: [f64; CYLINDERS],
    }

    /// Three steps of a loop that moves each ratio against an open-loop pattern x0 on an engine
    /// whose work moves `eta_true` and temperatures `gamma_true` per unit ratio, measured with
    /// the speed noise `noise` new in each interval; the observer starts from η = `eta_prior`.
    fn three_steps(eta_true: f64, gamma_true: f64, eta_prior: f64, noise: f64) -> Steps {
        three_steps_through(eta_true, gamma_true, eta_prior, noise, &Signature::zeros(), 0.0)
    }

    /// The same through a shaft whose response is the calibrated signature plus `miss`, with
    /// `signature_noise` (variance per unit |work|²) declared for it.
    fn three_steps_through(
        eta_true: f64,
        gamma_true: f64,
        eta_prior: f64,
        noise: f64,
        miss: &Signature,
        signature_noise: f64,
    ) -> Steps {
        let x0: [f64; CYLINDERS] = std::array::from_fn(open_loop_pattern);
        let a = Signature::from_fn(|r, k| 1e-3 * ((r + 1) as f64 * k as f64 * 0.3).cos());
        let mut observer = BalanceObserver::default();
        observer.follow(1e-3);
        let (mut last, mut moves, mut information, mut q_sum) = (None, 0.0, 0.0, [0.0; CYLINDERS]);
        for step in 0..3 {
            let q: [f64; CYLINDERS] = std::array::from_fn(|k| -0.7 * step as f64 * x0[k]);
            if step > 0 {
                let dq = Work::from_fn(|k, _| 0.7 * x0[k]);
                moves += dq.norm_squared();
                information += (a * dq).norm_squared() / (2.0 * noise);
            }
            for k in 0..CYLINDERS {
                q_sum[k] += q[k];
            }
            let x = Work::from_fn(|k, _| x0[k] + eta_true * q[k]);
            let obs = SpeedObservation {
                signature: a,
                deviation: (a + miss) * x,
                covariance: Covariance::identity() * noise,
                signature_noise: Components::repeat(signature_noise),
                block_noise: Components::repeat(noise),
                wander: Components::zeros(),
            };
            let t: [f64; CYLINDERS] = std::array::from_fn(|k| x0[k] + gamma_true * q[k] + 0.2);
            last = Some(observer.add(&obs, &t, &[true; CYLINDERS], &q, eta_prior));
        }
        // a new operating point starts afresh
        observer.follow(1.2e-3);
        assert_eq!(observer.steps, 0);
        Steps { means: last.expect("steps"), moves, information, q_sum }
    }

    /// Temperatures that move 1.5 times as much as the work per unit ratio, a speed read without
    /// noise: after two steps the observer has η (the speed's information swamps its prior) and
    /// γ (less its prior's pull: (γ·D + W·η)/(D + W) for moves D = Σ(Δq)²), and refers every
    /// reading back to the same open-loop pattern.
    #[test]
    fn the_loop_s_own_moves_are_taken_out() {
        let (eta_true, gamma_true) = (0.8, 1.2);
        let Steps { means, moves, q_sum, .. } = three_steps(eta_true, gamma_true, 0.9, 1e-16);
        assert!((means.eta - eta_true).abs() < 1e-6, "{}", means.eta);
        let expected = (gamma_true * moves + GAMMA_PRIOR_WEIGHT * means.eta) / (moves + GAMMA_PRIOR_WEIGHT);
        assert!((means.gamma - expected).abs() < 1e-12, "{} vs {expected}", means.gamma);
        assert!((means.gamma - gamma_true).abs() < 0.15 * (gamma_true - eta_true), "{}", means.gamma);
        for (k, (temperature, moved)) in means.temperature.iter().zip(q_sum).enumerate() {
            let left = (gamma_true - means.gamma) * moved / 3.0;
            assert!((temperature - 0.2 - open_loop_pattern(k) - left).abs() < 1e-12, "{k}: {temperature}");
        }
    }

    /// The open-loop pattern x0 the test loop moves against.
    fn open_loop_pattern(k: usize) -> f64 {
        0.03 * ((k as f64) * 0.7).sin()
    }

    /// Through a noisy speed η is the information-weighted mean of the speed's slope and the
    /// prior, and what it leaves of the loop's moves stays in the referred speed.
    #[test]
    fn eta_weighs_the_speed_against_its_prior() {
        let (eta_true, eta_prior, noise) = (0.8, 0.9, 1e-9);
        let Steps { means, information, q_sum, .. } = three_steps(eta_true, 1.2, eta_prior, noise);
        let expected = (eta_true * information + ETA_PRIOR_WEIGHT * eta_prior) / (information + ETA_PRIOR_WEIGHT);
        assert!((means.eta - expected).abs() < 1e-9, "{} vs {expected}", means.eta);
        assert!(information > 0.3 * ETA_PRIOR_WEIGHT && information < 3.0 * ETA_PRIOR_WEIGHT, "{information}");
        let a = means.speed.signature;
        let x0 = Work::from_fn(|k, _| open_loop_pattern(k));
        let left = Work::from_fn(|k, _| (eta_true - means.eta) * q_sum[k] / 3.0);
        assert!((means.speed.deviation - a * (x0 + left)).norm() < 1e-9 * (a * x0).norm());
    }

    /// A shaft that answers the loop's steps otherwise than the calibrated signature: every
    /// entry off by as much as the signature's own entries (1e-3 rms, a fixed pseudo-random
    /// draw), which the observation declares as the signature's error. Weighted by their blocks
    /// alone the changes take that miss for the loop's steps doing less than they do (η 0.50, the
    /// range's floor, against a true 0.8); with the error declared they weigh about as much as
    /// the prior 0.9, and η is 0.67.
    #[test]
    fn a_signature_error_is_not_taken_for_the_steps() {
        let sd = 1e-3;
        let hash = |r: usize, k: usize| ((r * 31 + k) as f64 * 12.9898).sin() * 43758.5453;
        let miss = Signature::from_fn(|r, k| sd * 12f64.sqrt() * (hash(r, k).fract().abs() - 0.5));
        let noise = 1e-12;
        let blind = three_steps_through(0.8, 1.2, 0.9, noise, &miss, 0.0).means.eta;
        let aware = three_steps_through(0.8, 1.2, 0.9, noise, &miss, sd * sd).means.eta;
        println!("η {blind:.3} with the blocks alone, {aware:.3} with the signature's error");
        assert!((aware - 0.8).abs() < 0.5 * (blind - 0.8).abs(), "{blind} {aware}");
    }

    /// The changes' scatter beyond their blocks' is learned, whatever the calibration's bound:
    /// 40 changes of an engine whose intervals each wander by W/2 (a change by W) beyond a block
    /// noise B, the bound 100·W.
    #[test]
    fn the_wander_is_learned_from_the_changes() {
        let (block, wander): (f64, f64) = (1e-10, 4e-10);
        let a = Signature::from_fn(|r, k| 1e-3 * ((r + 1) as f64 * k as f64 * 0.3).cos());
        let mut observer = BalanceObserver::default();
        observer.follow(1e-3);
        let mut state = 7u64;
        let mut uniform = move || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((state >> 11) as f64 + 0.5) / (1u64 << 53) as f64
        };
        let mut normal = move || (-2.0 * uniform().ln()).sqrt() * (std::f64::consts::TAU * uniform()).cos();
        let q = [0.0; CYLINDERS];
        for _ in 0..41 {
            let obs = SpeedObservation {
                signature: a,
                deviation: Components::from_fn(|_, _| (block + 0.5 * wander).sqrt() * normal()),
                covariance: Covariance::identity(),
                signature_noise: Components::zeros(),
                block_noise: Components::repeat(block),
                wander: Components::repeat(100.0 * wander),
            };
            observer.add(&obs, &[0.0; CYLINDERS], &[true; CYLINDERS], &q, 0.9);
        }
        let learned: f64 = (0..COMPONENTS).map(|r| observer.wander(r, 100.0 * wander)).sum::<f64>() / COMPONENTS as f64;
        assert!((learned / wander - 1.0).abs() < 0.3, "{learned:.3e} against {wander:.3e}");
    }
}

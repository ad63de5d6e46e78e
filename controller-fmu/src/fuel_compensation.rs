//! Progressive per-cylinder fuel compensation (paper 3.4, Figures 15–17): a ratio per cylinder
//! on the base quantity (1 none, 0 no injection), moved in steps that grow with the cylinder's
//! deviation but stay bounded, spaced so the thermocouples settle between steps, and kept
//! centred so the total fuel stays the governor's. A compensation counter stops adjusting when
//! steps go on without improving uniformity (Figure 17), and then goes back to the best ratios it
//! found rather than holding wherever it stopped: a loop whose estimate misleads it can never
//! leave the engine worse than the best it measured. Steps that make the spread clearly worse
//! than the best stop it at once, without waiting for the counter.

use serde::{Deserialize, Serialize};
use signals::cylinders::CYLINDERS;

/// A step counts as an improvement when the spread fell by at least this fraction.
const IMPROVEMENT: f64 = 0.05;
/// A spread this many times the best is clearly worse: beyond `speed_cv`'s scatter from one
/// interval to the next on a steady engine (about 15 %, and the best is the lowest of several).
const WORSENING: f64 = 1.3;
/// Steps in a row clearly worse than the best that stop the loop at once. Measured: on a uniform
/// engine whose thermocouples are biased (σ 8 K) the fusion may read the bias as work; `speed_cv`
/// then rose from 0.0019 to 0.0025 and 0.0032 in the two intervals after the loop started, while
/// the counter's ten steps outlast a 90 s run.
const WORSE_STEPS: i32 = 2;

#[derive(Debug, Clone, Copy)]
pub struct CompensationSettings {
    /// time between steps, s
    pub interval: f64,
    /// fraction of the estimated correction applied per step
    pub gain: f64,
    /// largest change of a ratio per step
    pub max_step: f64,
    /// largest distance of a ratio from 1
    pub max_deviation: f64,
    /// steps without improvement after which adjusting stops
    pub limit: i32,
}

/// Moves `ratio` of the `adjustable` cylinders against `relative_error` (each cylinder's
/// relative excess of fuel, as estimated), bounded per step and in total, then re-centres the
/// ratios of the `active` cylinders on 1 by moving the adjustable ones. Inactive cylinders get 0.
pub fn equalize(
    ratio: &mut [f64; CYLINDERS],
    relative_error: &[f64; CYLINDERS],
    adjustable: &[bool; CYLINDERS],
    active: &[bool; CYLINDERS],
    s: &CompensationSettings,
) {
    for k in 0..CYLINDERS {
        if adjustable[k] && active[k] {
            let step = (-s.gain * relative_error[k]).clamp(-s.max_step, s.max_step);
            ratio[k] = (ratio[k] + step).clamp(1.0 - s.max_deviation, 1.0 + s.max_deviation);
        }
    }
    let n_active = active.iter().filter(|&&a| a).count() as f64;
    let movable = |k: usize| adjustable[k] && active[k];
    let n_movable = (0..CYLINDERS).filter(|&k| movable(k)).count();
    if n_movable > 0 {
        let total: f64 = (0..CYLINDERS).filter(|&k| active[k]).map(|k| ratio[k]).sum();
        let shift = (n_active - total) / n_movable as f64;
        for k in (0..CYLINDERS).filter(|&k| movable(k)) {
            ratio[k] = (ratio[k] + shift).clamp(1.0 - s.max_deviation, 1.0 + s.max_deviation);
        }
    }
    for k in 0..CYLINDERS {
        if !active[k] {
            ratio[k] = 0.0;
        }
    }
}

/// The exhaust-temperature stage's estimate of each cylinder's relative fuel excess, and the
/// spread the compensation counter judges (the standard deviation of the temperature errors).
///
/// A cylinder's target is not the mean temperature but `offset` (K per unit ratio) times its
/// ratio's distance from the mean ratio: an injector that delivers too much through a higher
/// flow rate is corrected by a shorter injection, which removes the latest-burning fuel, and at
/// equal work such a cylinder runs colder than the others. `deviation` is each reading's
/// distance from the mean of the `used` ones; `rise` converts kelvin to relative fuel.
pub fn temperature_error(
    deviation: &[f64; CYLINDERS],
    used: &[bool; CYLINDERS],
    ratio: &[f64; CYLINDERS],
    offset: f64,
    rise: f64,
    dead_band: f64,
) -> ([f64; CYLINDERS], f64) {
    let n = used.iter().filter(|&&u| u).count().max(1) as f64;
    let mean_ratio = (0..CYLINDERS).filter(|&k| used[k]).map(|k| ratio[k]).sum::<f64>() / n;
    let miss: [f64; CYLINDERS] =
        std::array::from_fn(|k| if used[k] { deviation[k] - offset * (ratio[k] - mean_ratio) } else { 0.0 });
    let spread = (miss.iter().map(|m| m * m).sum::<f64>() / n).sqrt();
    let error = miss.map(|m| if m.abs() > dead_band { m / rise } else { 0.0 });
    (error, spread)
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct FuelCompensation {
    pub ratio: [f64; CYLINDERS],
    /// time of the next step (NaN until the loop first runs)
    next_step: f64,
    best_spread: f64,
    /// the ratios in force while the best spread was measured
    best_ratio: [f64; CYLINDERS],
    without_improvement: i32,
    /// steps in a row clearly worse than the best
    worse_in_a_row: i32,
    /// the compensation counter ran out: ratios are held
    pub frozen: bool,
}

impl Default for FuelCompensation {
    fn default() -> Self {
        FuelCompensation {
            ratio: [1.0; CYLINDERS],
            next_step: f64::NAN,
            best_spread: f64::INFINITY,
            best_ratio: [1.0; CYLINDERS],
            without_improvement: 0,
            worse_in_a_row: 0,
            frozen: false,
        }
    }
}

impl FuelCompensation {
    /// Whether a step is due at `time` (the first call only starts the clock); while the loop is
    /// held (`running` false) the clock restarts, so a step follows a settled interval.
    pub fn due(&mut self, time: f64, running: bool, s: &CompensationSettings) -> bool {
        if !running || self.frozen {
            self.next_step = f64::NAN;
            return false;
        }
        if self.next_step.is_nan() {
            self.next_step = time + s.interval;
            return false;
        }
        if time + 1e-12 >= self.next_step {
            self.next_step = time + s.interval;
            return true;
        }
        false
    }

    /// An interval measured before the loop started (`spread` of the ratios in force, the
    /// open-loop ones): the best to go back to if the steps make things worse.
    pub fn measure_unstarted(&mut self, spread: f64) {
        self.keep_if_best(spread);
    }

    /// Whether `spread` improves on the best by `IMPROVEMENT`; if so the ratios in force are the
    /// new best.
    fn keep_if_best(&mut self, spread: f64) -> bool {
        let better = spread < self.best_spread * (1.0 - IMPROVEMENT);
        if better {
            self.best_spread = spread;
            self.best_ratio = self.ratio;
        }
        better
    }

    /// One compensation step; `spread` is the uniformity measure (lower is better) of the ratios
    /// in force until now, which the counter judges progress by. Returns whether the counter has
    /// now stopped the loop (and put back the best ratios).
    pub fn step(
        &mut self,
        relative_error: &[f64; CYLINDERS],
        spread: f64,
        adjustable: &[bool; CYLINDERS],
        active: &[bool; CYLINDERS],
        s: &CompensationSettings,
    ) -> bool {
        if self.keep_if_best(spread) {
            self.without_improvement = 0;
        } else {
            self.without_improvement += 1;
        }
        self.worse_in_a_row = if spread > self.best_spread * WORSENING { self.worse_in_a_row + 1 } else { 0 };
        if self.without_improvement > s.limit || self.worse_in_a_row >= WORSE_STEPS {
            self.frozen = true;
            self.ratio = self.best_ratio;
            return true;
        }
        equalize(&mut self.ratio, relative_error, adjustable, active, s);
        false
    }

    /// Shielded cylinders keep ratio 0 even while the loop does not step.
    pub fn shield(&mut self, active: &[bool; CYLINDERS], s: &CompensationSettings) {
        if (0..CYLINDERS).any(|k| !active[k] && self.ratio[k] != 0.0) {
            equalize(&mut self.ratio, &[0.0; CYLINDERS], &[true; CYLINDERS], active, s);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn settings() -> CompensationSettings {
        CompensationSettings { interval: 8.0, gain: 0.7, max_step: 0.03, max_deviation: 0.15, limit: 3 }
    }

    #[test]
    fn steps_are_bounded_and_ratios_stay_centred() {
        let mut ratio = [1.0; CYLINDERS];
        let mut error = [0.0; CYLINDERS];
        error[0] = 0.2; // far too much fuel: one bounded step down
        error[1] = -0.01;
        equalize(&mut ratio, &error, &[true; CYLINDERS], &[true; CYLINDERS], &settings());
        let mean: f64 = ratio.iter().sum::<f64>() / CYLINDERS as f64;
        assert!((mean - 1.0).abs() < 1e-12);
        let shift = (0.03 - 0.007) / 20.0;
        assert!((ratio[0] - (1.0 - 0.03 + shift)).abs() < 1e-12, "{}", ratio[0]);
        assert!((ratio[1] - (1.0 + 0.007 + shift)).abs() < 1e-12);
    }

    #[test]
    fn a_held_cylinder_keeps_its_ratio_and_a_shielded_one_gets_zero() {
        let mut ratio = [1.0; CYLINDERS];
        ratio[4] = 1.05;
        let mut adjustable = [true; CYLINDERS];
        adjustable[4] = false; // failed sensor: held
        let mut active = [true; CYLINDERS];
        active[9] = false; // misfire: shielded
        let mut error = [0.0; CYLINDERS];
        error[4] = 0.5; // a failed sensor's nonsense must not move it
        equalize(&mut ratio, &error, &adjustable, &active, &settings());
        assert_eq!(ratio[4], 1.05);
        assert_eq!(ratio[9], 0.0);
        let total: f64 = ratio.iter().sum();
        assert!((total - 19.0).abs() < 1e-12, "{total}");
    }

    #[test]
    fn a_cylinder_compensated_down_is_balanced_when_it_runs_colder_by_the_offset() {
        // A3 runs 5 % lean of the others (mean ratio 1) and 8 K colder: with 160 K per unit
        // ratio that is its target, and the others' small warm excess is theirs
        let offset = 160.0;
        let mut ratio = [1.0 + 0.05 / 19.0; CYLINDERS];
        ratio[2] = 0.95;
        let deviation: [f64; CYLINDERS] = std::array::from_fn(|k| offset * (ratio[k] - 1.0));
        assert!(deviation.iter().sum::<f64>().abs() < 1e-9);
        let used = [true; CYLINDERS];
        let (error, spread) = temperature_error(&deviation, &used, &ratio, offset, 500.0, 0.3);
        assert!(error.iter().all(|&e| e == 0.0), "{error:?}");
        assert!(spread < 1e-9);
        // with no offset the same cylinder reads as lean and would get more fuel
        let (plain, plain_spread) = temperature_error(&deviation, &used, &ratio, 0.0, 500.0, 0.3);
        assert!((plain[2] - (-8.0 / 500.0)).abs() < 1e-12);
        assert!(plain_spread > 1.0);
    }

    #[test]
    fn the_counter_stops_a_loop_that_does_not_improve() {
        let s = settings();
        let mut c = FuelCompensation::default();
        let error = [0.0; CYLINDERS];
        assert!(!c.step(&error, 10.0, &[true; CYLINDERS], &[true; CYLINDERS], &s));
        for i in 0..s.limit {
            assert!(!c.step(&error, 10.0, &[true; CYLINDERS], &[true; CYLINDERS], &s), "step {i}");
        }
        assert!(c.step(&error, 10.0, &[true; CYLINDERS], &[true; CYLINDERS], &s));
        assert!(c.frozen);
        assert!(!c.due(100.0, true, &s));
    }

    /// Steps that make things worse end at the ratios of the best spread measured.
    #[test]
    fn the_counter_goes_back_to_the_best_ratios() {
        let s = settings();
        let mut c = FuelCompensation::default();
        let mut error = [0.0; CYLINDERS];
        error[2] = 0.01;
        let all = [true; CYLINDERS];
        assert!(!c.step(&error, 1.0, &all, &all, &s)); // spread 1.0 measured at ratios 1
        let after_first = c.ratio;
        // better: these ratios are the best
        assert!(!c.step(&error, 0.5, &all, &all, &s));
        // no better, but within the scatter: the counter counts
        assert!(!c.step(&error, 0.6, &all, &all, &s));
        assert!(!c.frozen);
        // clearly worse twice in a row: stopped at once
        assert!(!c.step(&error, 2.0, &all, &all, &s));
        assert!(c.step(&error, 2.0, &all, &all, &s));
        assert!(c.frozen);
        assert_eq!(c.ratio, after_first);
    }

    /// An interval that starts the loop far worse than the open-loop ones before it does not
    /// become the best: the steps on it that stay worse end at the open-loop ratios (without the
    /// open-loop intervals the first step's ratios were the best, 0.0011 against 0.0056).
    #[test]
    fn the_open_loop_intervals_are_the_first_best() {
        let s = settings();
        let mut c = FuelCompensation::default();
        let all = [true; CYLINDERS];
        c.measure_unstarted(0.0007);
        c.measure_unstarted(0.0006);
        let mut error = [0.0; CYLINDERS];
        error[4] = 0.02;
        assert!(!c.step(&error, 0.0056, &all, &all, &s));
        assert!(c.ratio != [1.0; CYLINDERS]);
        assert!(c.step(&error, 0.0011, &all, &all, &s));
        assert_eq!(c.ratio, [1.0; CYLINDERS]);
    }

    /// One interval clearly worse between good ones does not stop the loop.
    #[test]
    fn one_worse_interval_is_scatter() {
        let s = settings();
        let mut c = FuelCompensation::default();
        let all = [true; CYLINDERS];
        for spread in [1.0, 0.5, 0.8, 0.45, 0.7, 0.5] {
            assert!(!c.step(&[0.0; CYLINDERS], spread, &all, &all, &s), "{spread}");
        }
        assert!(!c.frozen);
    }

    #[test]
    fn steps_wait_a_full_interval_after_the_loop_is_released() {
        let s = settings();
        let mut c = FuelCompensation::default();
        assert!(!c.due(0.0, true, &s));
        assert!(!c.due(7.9, true, &s));
        assert!(c.due(8.0, true, &s));
        assert!(!c.due(9.0, false, &s)); // held: the clock restarts
        assert!(!c.due(9.1, true, &s));
        assert!(!c.due(17.0, true, &s));
        assert!(c.due(17.1, true, &s));
    }
}

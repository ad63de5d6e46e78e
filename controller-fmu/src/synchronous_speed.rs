//! The speed the governor works on: the tooth-period speed (`crank_speed`, no lag) less what
//! repeats at each crank angle of the cycle, learned by synchronous averaging. A tooth's speed
//! carries the flywheel ring's pitch errors (about 1 % per tooth as built), the firing ripple
//! and the flywheel's torsional vibration (the half orders the flexible shaft lets through, 0.4 %
//! at orders 4.5 and 5.5 at rated); a governor following them feeds fuel modulated in step with
//! the firing order, a spread across the cylinders of its own, while a cycle mean that removes
//! them lags by half a cycle. All three repeat with the cycle at a steady point: each 3° bin of
//! the cycle learns its tooth speed's mean ratio to the cycle-mean speed, and the governor gets
//! the tooth speed divided by its bin's ratio, or rather the cycle mean plus that cleaned speed's
//! excursion beyond a narrow band: steady, the cycle mean; in a transient, the tooth's quickness.

use serde::{Deserialize, Serialize};

use crate::cycle_speed::CycleSpeed;

const CYCLE: f64 = 4.0 * std::f64::consts::PI;
/// Teeth of the speed ring the ECU is configured for (3° pitch).
pub const TEETH: usize = 120;
/// Nominal angle between the ring's edges, rad.
pub const PITCH: f64 = 2.0 * std::f64::consts::PI / TEETH as f64;
/// Bins of the cycle: one per tooth, two revolutions per cycle (bin i + TEETH is tooth i again).
const BINS: usize = 2 * TEETH;

/// What the bins do with a sample, and what the governor gets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Learning {
    /// learn, and pass the cleaned tooth speed's excursion on
    Follow,
    /// the controller itself is changing the pattern for a few cycles (a cylinder cut out for
    /// the pressure loop's calibration): the bins neither learn that pattern nor let its
    /// excursion through, and the cycle mean alone is returned. Otherwise the unlearned pattern
    /// reaches the governor tooth by tooth, and at part load its fuel, modulated in step with the
    /// cycle, keeps a pattern the bins chase a cycle late: a limit cycle at the cycle frequency
    /// (fuel swinging 0 to full each cycle at 50 % load after twenty two-cycle cut-outs)
    Hold,
    /// the controller has just changed the pattern for good (a step of the pressure loop's
    /// ratios and trims): the bins learn the new pattern while the governor gets the cycle mean
    /// alone. Let through, the half-learned pattern set off bursts of the same limit cycle at 25 %
    /// load (fuel's standard deviation within the cycle 10–20 % of its mean for 4 s, after a step
    /// that moved the ratios by 0.1 %), which the loop's next interval read as a CA50 spread
    Relearn,
}
/// Weight of a new visit in a bin's learned ratio over the first `SETTLED_AFTER` visits (about 20
/// visits to learn it after a start), then the slower weight of the settled engine (about 100
/// cycles, 8 s at rated): learning at the first rate for good lets the governor's own fuel
/// modulation into the pattern it chases, and at part load that grows into a limit cycle at
/// the cycle frequency (fuel swinging 0 to full, 50 % load).
const FIRST_LEARNING_WEIGHT: f64 = 0.05;
const LEARNING_WEIGHT: f64 = 0.01;
const SETTLED_AFTER: u32 = 100;
/// Visits of every bin before the learned ratios are used (the cycle mean stands in until then).
const LEARNED_AFTER: u32 = 40;
/// Relative band about the cycle mean within which the governor gets the cycle mean itself: a
/// steady engine's cleaned speed keeps a residual of a few per mille (learning noise, the
/// governor's own action), and only a transient (a load step: the cycle mean lags it by about
/// 1 % at rated) needs the tooth speed's quickness.
const STEADY_BAND: f64 = 0.0015;
/// How far below its angle a sample is binned, rad. When the next edge is overdue, the angle
/// clock holds at that edge's nominal angle and the speed is still the last tooth's, as for
/// every sample before that edge; binned by its angle alone (floor of an exact multiple of the
/// pitch, either side by rounding) it was set against the next tooth's learned ratio, a pitch
/// error's worth (about 1 %) beyond the band, and the governor's kick grew into a burst of the
/// cycle-frequency limit cycle (thermocouple engine 4 of seed 7777 at 75 % load, open loop,
/// 66.6 s: fuel from 0.6 to 1.3 times its mean within a cycle for half a second).
const HELD_MARGIN: f64 = 1e-9;

/// A cycle whose passed excursions (relative to the cycle mean) have an RMS beyond this and a
/// mean below `OSCILLATING_MEAN` of it is a cycle of the limit cycle: the governor's own fuel,
/// modulated in step with the cycle, makes the pattern it then reacts to. A transient's
/// excursion keeps one sign for the cycle (a load step: the speed below its mean throughout).
const OSCILLATING_RMS: f64 = 2.0 * STEADY_BAND;
const OSCILLATING_MEAN: f64 = 0.5;
/// Cycles after such a cycle for which the governor gets the cycle mean alone while the bins
/// relearn (2 s at rated). Measured: TDC engine 4 of seed 7777 at 25 % load, open loop, burst
/// from 14 to 42 s with fuel's standard deviation within the cycle 60–80 % of its mean and the
/// cylinders' IMEP spread 5–23 %.
const QUIET_CYCLES: u32 = 25;

/// The bin of the tooth whose speed a sample at ECU angle `crank_angle` reads: the cycle's tooth
/// (0 .. 2·TEETH) of the last edge.
pub fn bin_of(crank_angle: f64) -> usize {
    let angle = (crank_angle - HELD_MARGIN).rem_euclid(CYCLE);
    ((angle / CYCLE * BINS as f64) as usize).min(BINS - 1)
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SynchronousSpeed {
    cycle: CycleSpeed,
    /// each bin's learned tooth speed over cycle-mean speed, less 1 (a Vec: serde stops at 32)
    ratio: Vec<f64>,
    visits: Vec<u32>,
    /// the passed excursions of the cycle under way
    excursions: Excursions,
    /// cycles left for which only the cycle mean is passed on
    quiet_cycles: u32,
}

/// Sums over one cycle of the relative excursions passed on to the governor.
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize)]
struct Excursions {
    last_angle: f64,
    count: u32,
    sum: f64,
    sum_of_squares: f64,
}

impl Excursions {
    /// Adds one sample's passed excursion; at the cycle's wrap returns whether the cycle that
    /// ended oscillated (and starts the next), None within a cycle.
    fn add(&mut self, crank_angle: f64, passed: f64) -> Option<bool> {
        let wrapped = crank_angle + std::f64::consts::PI < self.last_angle;
        self.last_angle = crank_angle;
        let mut ended = None;
        if wrapped && self.count > 0 {
            let n = self.count as f64;
            let (mean, rms) = (self.sum / n, (self.sum_of_squares / n).sqrt());
            ended = Some(rms > OSCILLATING_RMS && mean.abs() < OSCILLATING_MEAN * rms);
            *self = Excursions { last_angle: crank_angle, ..Excursions::default() };
        }
        self.count += 1;
        self.sum += passed;
        self.sum_of_squares += passed * passed;
        ended
    }
}

impl Default for SynchronousSpeed {
    fn default() -> Self {
        SynchronousSpeed {
            cycle: CycleSpeed::default(),
            ratio: vec![0.0; BINS],
            visits: vec![0; BINS],
            excursions: Excursions::default(),
            quiet_cycles: 0,
        }
    }
}

impl SynchronousSpeed {
    /// Takes the angle clock `crank_angle` (rad, [0, 4π)) and `tooth_speed` at `time`; returns
    /// the tooth speed without its learned periodic part (the cycle mean until learned, and
    /// unless `learning` is `Follow`).
    pub fn sample(&mut self, time: f64, crank_angle: f64, tooth_speed: f64, learning: Learning) -> f64 {
        let mean = self.cycle.sample(time, crank_angle, tooth_speed);
        if !(mean > 1.0 && tooth_speed > 1.0) {
            return mean.max(tooth_speed);
        }
        if learning == Learning::Hold {
            return mean;
        }
        let bin = bin_of(crank_angle);
        let deviation = tooth_speed / mean - 1.0;
        let learned = self.visits[bin] >= LEARNED_AFTER;
        let cleaned = tooth_speed / (1.0 + self.ratio[bin]);
        let weight = if self.visits[bin] < SETTLED_AFTER { FIRST_LEARNING_WEIGHT } else { LEARNING_WEIGHT };
        self.ratio[bin] += (deviation - self.ratio[bin]) * weight;
        self.visits[bin] = self.visits[bin].saturating_add(1);
        if !learned || learning == Learning::Relearn {
            return mean;
        }
        // the cleaned speed's excursion beyond the band, added to the cycle mean
        let band = STEADY_BAND * mean;
        let excursion = cleaned - mean;
        let passed = excursion.signum() * (excursion.abs() - band).max(0.0);
        match self.excursions.add(crank_angle, passed / mean) {
            Some(true) => self.quiet_cycles = QUIET_CYCLES,
            Some(false) => self.quiet_cycles = self.quiet_cycles.saturating_sub(1),
            None => {}
        }
        if self.quiet_cycles > 0 {
            return mean;
        }
        mean + passed
    }

    /// Bin `bin`'s learned tooth speed over the cycle-mean speed, less 1 (None until learned).
    pub fn learned_ratio(&self, bin: usize) -> Option<f64> {
        (self.visits[bin] >= LEARNED_AFTER).then(|| self.ratio[bin])
    }

    /// Whether a cycle of the limit cycle was seen within the last `QUIET_CYCLES` cycles: the
    /// crank speed of that time carries the governor's own modulation, not only the cylinders'.
    pub fn quieting(&self) -> bool {
        self.quiet_cycles > 0
    }

    pub fn is_consistent(&self) -> bool {
        self.cycle.is_consistent() && self.ratio.len() == BINS && self.visits.len() == BINS
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An angle clock held at an edge reads the tooth before it, whichever way its nominal angle
    /// rounds; angles within a tooth keep their bin, and the cycle's wrap its last bin.
    #[test]
    fn a_sample_held_at_the_next_edge_is_binned_with_the_tooth_before() {
        let pitch = CYCLE / BINS as f64;
        for last in [0usize, 1, 57, 219, 239] {
            let held = ((last as f64 * pitch) + pitch).rem_euclid(CYCLE);
            for angle in [held, f64::from_bits(held.to_bits() + 1), f64::from_bits(held.to_bits().max(1) - 1)] {
                assert_eq!(bin_of(angle), last, "{last}: {angle}");
            }
            assert_eq!(bin_of(last as f64 * pitch + 0.5 * pitch), last);
            assert_eq!(bin_of(last as f64 * pitch + 1e-6), last);
        }
    }

    /// A learned engine whose tooth speed takes on a pattern within the cycle that the bins have
    /// not learned (1 %, ten periods per cycle: the governor's own fuel modulation): after the
    /// cycle it first shows in, the governor gets the cycle mean (within 0.1 % of the true speed),
    /// not the pattern's excursions beyond the band (up to 0.85 %), and the speed reads as
    /// quieting (not before the pattern).
    #[test]
    fn an_oscillation_within_the_cycle_is_not_passed_on() {
        let omega = 157.0;
        let step = 1e-3;
        let mut s = SynchronousSpeed::default();
        let mut angle: f64 = 0.0;
        let cycle_time = CYCLE / omega;
        let (mut passed_before, mut worst_after): (f64, f64) = (0.0, 0.0);
        let mut quiet_before = false;
        for n in 0..20_000 {
            let t = n as f64 * step;
            angle += omega * step;
            let wave = if t >= 15.0 { 0.01 * (10.0 * angle).sin() } else { 0.0 };
            let cleaned = s.sample(t, angle % CYCLE, omega * (1.0 + wave), Learning::Follow);
            let deviation = (cleaned / omega - 1.0).abs();
            quiet_before |= t < 15.0 && s.quieting();
            if (15.0..15.0 + cycle_time).contains(&t) {
                passed_before = passed_before.max(deviation);
            } else if (15.0 + 2.5 * cycle_time..15.0 + 20.0 * cycle_time).contains(&t) {
                worst_after = worst_after.max(deviation);
            }
        }
        assert!(passed_before > 0.005, "{passed_before}");
        assert!(worst_after < 1e-3, "{worst_after}");
        assert!(!quiet_before && s.quieting());
    }

    /// A shaft at constant speed whose tooth speed reads a fixed pattern per bin (ring errors,
    /// half orders) of 1 % and more: once learned, the governor's speed is the true speed within
    /// a small fraction of the pattern; a step of the true speed shows at once (less the band),
    /// not after a cycle.
    #[test]
    fn the_learned_pattern_leaves_the_true_speed() {
        let omega = 157.0;
        let step = 1e-3;
        let pattern = |angle: f64| 0.01 * (4.5 * angle / 2.0).sin() + 0.005 * (77.0 * angle).cos();
        let mut s = SynchronousSpeed::default();
        let mut angle = 0.0;
        let mut worst: f64 = 0.0;
        for n in 0..20_000 {
            let t = n as f64 * step;
            let speed = if t < 19.0 { omega } else { 0.95 * omega };
            angle += speed * step;
            let bin_angle = ((angle % CYCLE) / CYCLE * BINS as f64).floor() * CYCLE / BINS as f64;
            let cleaned = s.sample(t, angle % CYCLE, speed * (1.0 + pattern(bin_angle)), Learning::Follow);
            if (15.0..19.0).contains(&t) {
                worst = worst.max((cleaned / omega - 1.0).abs());
            }
            if (19.0 + 2.0 * step..19.0 + 5.0 * step).contains(&t) {
                // the step reads within the band and a per mille at once (the cycle mean would
                // still read about the old speed)
                assert!((cleaned / (0.95 * omega) - 1.0).abs() < STEADY_BAND + 1e-3, "{t}: {cleaned}");
            }
        }
        assert!(worst < 1e-3, "{worst}");
    }
}

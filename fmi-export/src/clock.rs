//! Simulation time kept as origin + n * h, so a constant communication step never accumulates
//! rounding drift; a change of step size starts a new origin.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Clock {
    origin: f64,
    step: f64,
    steps: u64,
}

/// Two step sizes closer than this (relative) are the same step: masters that compute
/// h = t_next - t jitter in the last bits.
const SAME_STEP: f64 = 1e-9;

impl Clock {
    pub fn new(start: f64) -> Self {
        Clock { origin: start, step: 0.0, steps: 0 }
    }

    pub fn now(&self) -> f64 {
        self.origin + self.steps as f64 * self.step
    }

    /// Time after a step of `h` from now, as the clock will report it after [`Self::advance`].
    pub fn after(&self, h: f64) -> f64 {
        if self.is_current_step(h) {
            self.origin + (self.steps + 1) as f64 * self.step
        } else {
            self.now() + h
        }
    }

    fn is_current_step(&self, h: f64) -> bool {
        (h - self.step).abs() <= SAME_STEP * self.step
    }

    pub fn advance(&mut self, h: f64) {
        if !self.is_current_step(h) {
            self.origin = self.now();
            self.step = h;
            self.steps = 0;
        }
        self.steps += 1;
    }

    /// Whether the master's communication point agrees with this clock: within a relative
    /// 1e-9 of the time, and never by more than 1 % of the step being taken.
    pub fn agrees_with(&self, master_time: f64, h: f64) -> bool {
        let now = self.now();
        let tolerance = (1e-9 * now.abs().max(1.0)).min(0.01 * h.abs().max(1e-12));
        (master_time - now).abs() <= tolerance
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_step_does_not_drift() {
        let mut c = Clock::new(0.0);
        let mut accumulated = 0.0;
        for _ in 0..1_000_000 {
            c.advance(1e-4);
            accumulated += 1e-4;
        }
        assert_eq!(c.now(), 100.0);
        assert!((accumulated - 100.0f64).abs() > 1e-10, "accumulation drifts; the clock does not");
    }

    #[test]
    fn variable_steps_add_up() {
        let mut c = Clock::new(1.0);
        c.advance(0.5);
        c.advance(0.25);
        c.advance(0.25);
        assert_eq!(c.now(), 2.0);
        assert!(c.agrees_with(2.0, 0.1));
        assert!(!c.agrees_with(1.9, 0.1));
    }
}

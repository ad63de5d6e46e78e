//! Rail-pressure control (paper Figure 12, "rail pressure"): set point from the injection map,
//! a PI loop on the pump metering command with its integral held inside the command's range.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct RailControl {
    integral: f64,
}

impl RailControl {
    /// Pump command 0..1 for the set point and the measured rail pressure.
    pub fn step(&mut self, setpoint: f64, measured: f64, gain: f64, integral_time: f64, step: f64) -> f64 {
        let error = (setpoint - measured) / setpoint.max(1e5);
        self.integral = (self.integral + gain / integral_time * error * step).clamp(0.0, 1.0);
        (gain * error + self.integral).clamp(0.0, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integral_finds_the_command_that_holds_the_set_point() {
        // a rail that needs 0.62 of full delivery to stay at 1500 bar (linear plant)
        let mut rail = RailControl::default();
        let mut pressure = 1000e5;
        for _ in 0..200_000 {
            let command = rail.step(1500e5, pressure, 2.0, 0.3, 1e-4);
            pressure += (command - 0.62) * 5e9 * 1e-4;
        }
        assert!((pressure - 1500e5).abs() < 1e5, "{}", pressure / 1e5);
        assert!((rail.integral - 0.62).abs() < 1e-3);
    }
}

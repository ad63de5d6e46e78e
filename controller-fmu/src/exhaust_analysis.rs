//! Exhaust-temperature signal analysis (paper 3.2, Figures 13–14): the signals count only after
//! the engine has run a set time; a reading outside the sensor's range marks that cylinder's
//! sensor failed and excludes it; mean and standard deviation over the valid cylinders, and each
//! cylinder's deviation from that mean.

use serde::{Deserialize, Serialize};
use signals::cylinders::CYLINDERS;

/// The analysis of one set of readings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExhaustStatistics {
    /// the cylinders whose reading took part (valid sensor, not shielded)
    pub used: [bool; CYLINDERS],
    pub mean: f64,
    pub standard_deviation: f64,
    /// reading minus the mean, K (0 for cylinders not used)
    pub deviation: [f64; CYLINDERS],
}

/// Sensor-failure memory: once a reading leaves the range the sensor stays failed (a broken
/// thermocouple that comes back is not trusted again until the controller restarts).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct SensorCheck {
    pub failed: [bool; CYLINDERS],
}

impl SensorCheck {
    /// Marks sensors whose reading is outside [`minimum`, `maximum`]; returns the cylinders that
    /// failed with this reading.
    pub fn check(&mut self, readings: &[f64], minimum: f64, maximum: f64) -> [bool; CYLINDERS] {
        let mut newly = [false; CYLINDERS];
        for k in 0..CYLINDERS {
            let reading = readings[k];
            let bad = !(minimum..=maximum).contains(&reading);
            if bad && !self.failed[k] {
                self.failed[k] = true;
                newly[k] = true;
            }
        }
        newly
    }
}

/// Mean, standard deviation and deviations of `readings` over the cylinders not `excluded`.
pub fn statistics(readings: &[f64], excluded: &[bool; CYLINDERS]) -> ExhaustStatistics {
    let used: [bool; CYLINDERS] = std::array::from_fn(|k| !excluded[k]);
    let n = used.iter().filter(|&&u| u).count();
    if n == 0 {
        return ExhaustStatistics { used, mean: 0.0, standard_deviation: 0.0, deviation: [0.0; CYLINDERS] };
    }
    let mean = (0..CYLINDERS).filter(|&k| used[k]).map(|k| readings[k]).sum::<f64>() / n as f64;
    let variance = (0..CYLINDERS).filter(|&k| used[k]).map(|k| (readings[k] - mean).powi(2)).sum::<f64>() / n as f64;
    let deviation = std::array::from_fn(|k| if used[k] { readings[k] - mean } else { 0.0 });
    ExhaustStatistics { used, mean, standard_deviation: variance.sqrt(), deviation }
}

/// Coefficient of variation (standard deviation over |mean|) of the values whose `used` is true.
pub fn coefficient_of_variation(values: &[f64], used: &[bool]) -> f64 {
    let n = used.iter().filter(|&&u| u).count();
    if n < 2 {
        return 0.0;
    }
    let mean = values.iter().zip(used).filter(|(_, &u)| u).map(|(v, _)| v).sum::<f64>() / n as f64;
    let variance = values.iter().zip(used).filter(|(_, &u)| u).map(|(v, _)| (v - mean).powi(2)).sum::<f64>() / n as f64;
    if mean.abs() < 1e-12 {
        return 0.0;
    }
    variance.sqrt() / mean.abs()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn out_of_range_sensor_is_failed_and_left_out() {
        let mut readings = [800.0; CYLINDERS];
        readings[3] = 1773.15; // open circuit reads above range
        readings[7] = 23.15; // short circuit below
        let mut check = SensorCheck::default();
        let newly = check.check(&readings, 100.0, 1400.0);
        assert!(newly[3] && newly[7] && newly.iter().filter(|&&n| n).count() == 2);
        // failed stays failed when the reading comes back
        readings[3] = 800.0;
        let again = check.check(&readings, 100.0, 1400.0);
        assert!(!again[3] && check.failed[3]);
        let stats = statistics(&readings, &check.failed);
        assert_eq!(stats.mean, 800.0);
        assert_eq!(stats.standard_deviation, 0.0);
        assert!(!stats.used[3] && !stats.used[7]);
    }

    #[test]
    fn a_ramp_of_one_cylinder_shows_in_its_deviation() {
        let mut readings = [800.0; CYLINDERS];
        for step in 0..10 {
            readings[5] = 800.0 + 2.0 * step as f64;
            let stats = statistics(&readings, &[false; CYLINDERS]);
            let rise = 2.0 * step as f64;
            // the others' deviation is -rise/20, the ramped one's 19/20 of it
            assert!((stats.deviation[5] - rise * 19.0 / 20.0).abs() < 1e-9);
            assert!((stats.deviation[0] + rise / 20.0).abs() < 1e-9);
            let expected_sd = rise * (19.0f64).sqrt() / 20.0;
            assert!((stats.standard_deviation - expected_sd).abs() < 1e-9);
        }
    }
}

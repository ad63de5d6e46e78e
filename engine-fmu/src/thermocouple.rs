//! Exhaust thermocouples: type K in the exhaust port, a first-order lag on the gas temperature,
//! the sensor's range, and the faults `thermocouple_fault[k]` injects.

/// First-order time constant of a 3 mm sheathed probe in exhaust flow, s.
pub const TIME_CONSTANT: f64 = 3.0;
/// Measuring range of type K, K (−200 … +1200 °C).
pub const RANGE: (f64, f64) = (73.15, 1473.15);
/// What an open circuit reads (above range) and a short circuit reads (below range), K.
pub const OPEN_CIRCUIT_READING: f64 = 1773.15;
pub const SHORT_CIRCUIT_READING: f64 = 23.15;

/// The sensor's new reading after `dt` with the gas at `gas_temperature`.
#[inline]
pub fn reading(sensor_temperature: &mut f64, last_reading: f64, gas_temperature: f64, fault: i32, dt: f64) -> f64 {
    // the probe's own temperature follows the gas whatever the wiring does
    *sensor_temperature += (gas_temperature - *sensor_temperature) * (dt / TIME_CONSTANT).min(1.0);
    match fault {
        1 => OPEN_CIRCUIT_READING,
        2 => SHORT_CIRCUIT_READING,
        3 => last_reading,
        _ => sensor_temperature.clamp(RANGE.0, RANGE.1),
    }
}

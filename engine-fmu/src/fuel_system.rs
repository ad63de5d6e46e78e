//! Common rail and injectors: rail pressure dynamics (equation 7) and injector flow
//! (equation 8).

use serde::{Deserialize, Serialize};

pub const FUEL_DENSITY: f64 = 830.0;
/// Bulk modulus of diesel fuel, Pa (E of equation 7)
pub const BULK_MODULUS: f64 = 1.5e9;
/// Rail, pipes and injector volumes of 20 cylinders, m³ (V_rail of equation 7)
pub const RAIL_VOLUME: f64 = 4.0e-4;
/// Pump delivery at full command and rated speed, kg/s (about twice the rated fuel flow)
pub const PUMP_CAPACITY: f64 = 0.45;
/// Injector control and return leakage per unit rail pressure, kg/(s Pa)
pub const LEAKAGE: f64 = 8.0e-10;
/// Pressure-relief valve: opening pressure, Pa, and flow per Pa above it
pub const RELIEF_PRESSURE: f64 = 2400e5;
const RELIEF_FLOW: f64 = 1.0e-8;
/// Eq. 8 areas: needle seat (fully lifted) and 9 nozzle holes of 0.30 mm, and flow-loss
/// coefficients ζ = 1/Cd².
pub const SEAT_AREA: f64 = 2.5e-6;
pub const SEAT_LOSS: f64 = 1.0 / (0.8 * 0.8);
pub const NOZZLE_AREA: f64 = 9.0 * std::f64::consts::PI / 4.0 * 0.30e-3 * 0.30e-3;
pub const NOZZLE_LOSS: f64 = 1.0 / (0.72 * 0.72);
/// Energizing time that does not lift the needle (hydraulic dead time), s
pub const DEAD_TIME: f64 = 0.1e-3;

/// Injector mass flow, kg/s, equation 8: sqrt(2 ρ (p_rail − p_cyl) / (ζ_NS/A_NS² + ζ_NH/A_NH²)).
#[inline]
pub fn injector_flow(rail_pressure: f64, cylinder_pressure: f64) -> f64 {
    let dp = (rail_pressure - cylinder_pressure).max(0.0);
    let resistance = SEAT_LOSS / (SEAT_AREA * SEAT_AREA) + NOZZLE_LOSS / (NOZZLE_AREA * NOZZLE_AREA);
    (2.0 * FUEL_DENSITY * dp / resistance).sqrt()
}

/// Velocity of the fuel leaving the nozzle, m/s.
#[inline]
pub fn spray_velocity(mass_flow: f64) -> f64 {
    mass_flow / (FUEL_DENSITY * NOZZLE_AREA)
}

/// Pump delivery, kg/s: proportional to metering command and pump (= engine) speed.
#[inline]
pub fn pump_flow(command: f64, engine_speed: f64, rated_speed: f64) -> f64 {
    command.clamp(0.0, 1.0) * PUMP_CAPACITY * (engine_speed / rated_speed).max(0.0)
}

/// Rail state.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct Rail {
    pub pressure: f64,
}

impl Rail {
    /// Equation 7: dp/dt = E / (V ρ) · (ṁ_pump − ṁ_inj − ṁ_leak).
    #[inline]
    pub fn advance(&mut self, dt: f64, pump: f64, injected_flow: f64) {
        let leak = LEAKAGE * self.pressure + RELIEF_FLOW * (self.pressure - RELIEF_PRESSURE).max(0.0);
        let dp = BULK_MODULUS / (RAIL_VOLUME * FUEL_DENSITY) * (pump - injected_flow - leak) * dt;
        self.pressure = (self.pressure + dp).max(1.0e5);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn injector_delivers_the_class_quantity() {
        // about 800 mg in 25–35 deg CA at 1500 r/min and 1700 bar
        let flow = injector_flow(1700e5, 100e5);
        let time = 0.8e-3 / flow;
        let degrees = time * 1500.0 * 6.0;
        assert!((25.0..35.0).contains(&degrees), "{degrees} deg CA");
    }

    #[test]
    fn steady_rail_pressure_rises_with_the_pump_command() {
        let rated = 157.08;
        let mut last = 0.0;
        for command in [0.3, 0.45, 0.6] {
            let mut rail = Rail { pressure: 1e5 };
            for _ in 0..200_000 {
                rail.advance(1e-5, pump_flow(command, rated, rated), 0.1);
            }
            // the steady state of equation 7 with linear leakage: p = (pump − injection) / leakage
            let expected = (command * PUMP_CAPACITY - 0.1) / LEAKAGE;
            assert!((rail.pressure - expected).abs() / expected < 0.02, "{command}: {} vs {expected}", rail.pressure);
            assert!(rail.pressure > last);
            last = rail.pressure;
        }
    }
}

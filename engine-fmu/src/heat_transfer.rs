//! Wall heat transfer, equation 1 of the paper (Q_w = A α_w (T_c − T_w)), with the Woschni
//! coefficient (engine-class-data.md): α = 3.26 p[kPa]^0.8 T^-0.53 D^-0.2 w^0.8.

use serde::{Deserialize, Serialize};

use crate::geometry::{Kinematics, DISPLACEMENT};

/// Wall temperatures of head, piston and liner at rated load, K (typical for a high-speed diesel).
pub const RATED_WALL_TEMPERATURES: [f64; 3] = [560.0, 590.0, 430.0];
/// Jacket coolant temperature the walls fall to without heat load, K.
pub const JACKET_COOLANT_TEMPERATURE: f64 = 358.0;
/// Cycle-mean wall heat flow of one cylinder at rated load, W.
pub const RATED_WALL_HEAT_FLOW: f64 = 45.0e3;
/// Thermal time constant of the combustion-chamber walls, s.
pub const WALL_TIME_CONSTANT: f64 = 10.0;

/// Head, piston and liner temperatures, K, for a wall heat load (cycle-mean wall heat flow over
/// its rated value): conduction through the wall to the coolant makes the temperature rise over
/// the coolant proportional to the heat flux, so lightly loaded walls run cooler.
#[inline]
pub fn wall_temperatures(heat_load: f64) -> [f64; 3] {
    let load = heat_load.clamp(0.0, 1.5);
    RATED_WALL_TEMPERATURES.map(|rated| JACKET_COOLANT_TEMPERATURE + (rated - JACKET_COOLANT_TEMPERATURE) * load)
}

/// The wall heat load after a cycle of `cycle_time` s that lost `wall_heat` J: first-order lag
/// with the walls' thermal time constant.
#[inline]
pub fn next_heat_load(heat_load: f64, wall_heat: f64, cycle_time: f64) -> f64 {
    let target = (wall_heat / cycle_time.max(1e-3) / RATED_WALL_HEAT_FLOW).max(0.0);
    heat_load + (target - heat_load) * (cycle_time / WALL_TIME_CONSTANT).min(1.0)
}

/// Woschni C1: gas exchange and closed valves.
const C1_GAS_EXCHANGE: f64 = 6.18;
const C1_CLOSED: f64 = 2.28;
/// Woschni C2 from the start of combustion through expansion (0 before), m/(s K).
const C2_COMBUSTION: f64 = 3.24e-3;
/// Calibration multiplier on the Woschni coefficient (matches the wall-heat share of this engine class).
pub const WOSCHNI_MULTIPLIER: f64 = 1.0;

/// D^-0.2 of the Woschni correlation for the 170 mm bore (0.170^-0.2).
const BORE_FACTOR: f64 = 1.425_312_9;

/// Reference state at inlet-valve closing, for Woschni's combustion term.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct ClosingState {
    pub pressure: f64,
    pub temperature: f64,
    pub volume: f64,
}

/// Heat flow from gas to walls, W (equation 1 summed over head, piston, liner).
#[inline]
pub fn wall_heat_flow(
    pressure: f64,
    temperature: f64,
    geometry: &Kinematics,
    mean_piston_speed: f64,
    valves_closed: bool,
    combustion_started: bool,
    closing: &ClosingState,
    walls: &[f64; 3],
) -> f64 {
    let mut w = if valves_closed { C1_CLOSED } else { C1_GAS_EXCHANGE } * mean_piston_speed;
    if valves_closed && combustion_started {
        // motored pressure: polytropic compression/expansion from inlet closing
        let motored = closing.pressure * (1.35 * (closing.volume / geometry.volume).ln()).exp();
        let combustion = C2_COMBUSTION * DISPLACEMENT * closing.temperature / (closing.pressure * closing.volume)
            * (pressure - motored).max(0.0);
        w += combustion;
    }
    let w = w.max(0.1);
    // (p w)^0.8 T^-0.53 from two logarithms and one exp (powf is the costliest call here)
    let alpha = WOSCHNI_MULTIPLIER * 3.26 * BORE_FACTOR * (0.8 * (pressure * 1e-3 * w).ln() - 0.53 * temperature.ln()).exp();
    let areas = [geometry.area_head, geometry.area_piston, geometry.area_liner];
    let mut q = 0.0;
    for i in 0..3 {
        q += areas[i] * alpha * (temperature - walls[i]);
    }
    q
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{kinematics, BORE};

    #[test]
    fn woschni_coefficient_has_the_right_magnitude() {
        // near TDC of a loaded engine: ~100 bar, 1200 K, c_m 10.75 m/s gives 1–3 kW/(m² K)
        let g = kinematics(0.0, 0.25);
        let closing = ClosingState { pressure: 4e5, temperature: 330.0, volume: 5e-3 };
        let q = wall_heat_flow(100e5, 1200.0, &g, 10.75, true, true, &closing, &RATED_WALL_TEMPERATURES);
        let area: f64 = g.area_head + g.area_piston + g.area_liner;
        let mean_wall = 560.0;
        let alpha = q / (area * (1200.0 - mean_wall));
        assert!((800.0..4000.0).contains(&alpha), "alpha {alpha}");
    }

    #[test]
    fn bore_factor_is_the_bore_to_the_minus_one_fifth() {
        assert!((BORE_FACTOR - BORE.powf(-0.2)).abs() < 1e-6);
    }

    #[test]
    fn walls_settle_at_the_temperature_of_their_heat_load() {
        // a cylinder losing half the rated heat flow for long enough: walls halfway to coolant
        let mut load = 1.0;
        for _ in 0..2000 {
            load = next_heat_load(load, 0.5 * RATED_WALL_HEAT_FLOW * 0.08, 0.08);
        }
        assert!((load - 0.5).abs() < 1e-3, "{load}");
        let walls = wall_temperatures(load);
        for (wall, rated) in walls.iter().zip(RATED_WALL_TEMPERATURES) {
            assert!((wall - (JACKET_COOLANT_TEMPERATURE + rated) / 2.0).abs() < 0.5);
        }
    }
}

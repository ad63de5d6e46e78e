//! Charge-air intercooler, equations 5 and 6: the heat the air loses is the heat the coolant
//! gains. Equation 5's exponential form is the counter-flow heat-exchanger relation; it is
//! solved here in its effectiveness–NTU form, and equation 6 gives the coolant outlet.

use crate::elementary::exp;

/// Heat-transfer conductance C_sw, W/K, and coolant flow, kg/s, and its specific heat.
pub const CONDUCTANCE: f64 = 16_000.0;
pub const COOLANT_FLOW: f64 = 6.0;
pub const COOLANT_CP: f64 = 4180.0;
const AIR_CP: f64 = 1010.0;

/// Air temperature after the cooler T_s and coolant outlet temperature T_wo, K, for air entering
/// at `air_in` (T_K) with `air_flow` kg/s and coolant entering at `coolant_in` (T_wi).
pub fn cool(air_in: f64, air_flow: f64, coolant_in: f64) -> (f64, f64) {
    let air = (air_flow * AIR_CP).max(1e-6);
    let coolant = COOLANT_FLOW * COOLANT_CP;
    let (c_min, c_max) = if air < coolant { (air, coolant) } else { (coolant, air) };
    let ratio = c_min / c_max;
    let ntu = CONDUCTANCE / c_min;
    let e = exp(-ntu * (1.0 - ratio));
    let effectiveness = if (1.0 - ratio).abs() < 1e-9 { ntu / (1.0 + ntu) } else { (1.0 - e) / (1.0 - ratio * e) };
    let heat = effectiveness * c_min * (air_in - coolant_in);
    let air_out = air_in - heat / air;
    // equation 6: T_wo = T_wi + (ṁ_s c_ps / ṁ_w c_pw) (T_K − T_s)
    let coolant_out = coolant_in + air / coolant * (air_in - air_out);
    (air_out, coolant_out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn energy_balances_and_effectiveness_is_in_class() {
        let (air_out, coolant_out) = cool(480.0, 5.5, 308.0);
        let lost = 5.5 * AIR_CP * (480.0 - air_out);
        let gained = COOLANT_FLOW * COOLANT_CP * (coolant_out - 308.0);
        assert!((lost - gained).abs() / lost < 1e-12);
        let effectiveness = (480.0 - air_out) / (480.0 - 308.0);
        assert!((0.85..0.95).contains(&effectiveness), "{effectiveness}");
    }
}

//! Heat loss of the exhaust gas in the water-cooled exhaust ports between valve and manifold,
//! which sets the cylinder-outlet temperature the port thermocouple sees. Caton–Heywood pipe
//! correlation for exhaust ports, Nu = 0.0483 Re^0.783 (Caton & Heywood, Int. J. Heat Mass
//! Transfer 24, 1981), applied as a heat exchanger with a wall at constant temperature.

use crate::elementary::{exp, ln};
use crate::gas;

/// Two ports per cylinder, each of this hydraulic diameter and length to the cylinder-outlet thermocouple, m.
const PORTS: f64 = 2.0;
const PORT_DIAMETER: f64 = 0.045;
const PORT_LENGTH: f64 = 0.25;
/// Port wall temperature (water-cooled cylinder head), K.
pub const PORT_WALL_TEMPERATURE: f64 = 420.0;
const PRANDTL: f64 = 0.7;

/// Dynamic viscosity of exhaust gas, Pa s: μ = 3.3e-7 T^0.7 (3.9e-5 at 900 K).
const VISCOSITY_COEFFICIENT: f64 = 3.3e-7;
const VISCOSITY_EXPONENT: f64 = 0.7;
/// Reynolds exponent of the transfer units, from Nu ∝ Re^0.783.
const REYNOLDS_EXPONENT: f64 = 0.783 - 1.0;

/// Temperature, K, of gas that left the cylinder at `temperature` with mass flow `mass_flow`
/// kg/s, after the ports. With h A / (ṁ cp) and Re = 4 ṁ / (π d μ) the number of transfer
/// units is 0.0483 · 4 L / (Pr d) · Re^-0.217, independent of the gas properties but μ;
/// Re's power is built from logarithms (no powf in the integration loop); `ln_temperature` is
/// the cylinder's, taken once per step for the wall heat transfer too.
#[inline(always)]
pub fn outlet_temperature(temperature: f64, ln_temperature: f64, mass_flow: f64) -> f64 {
    if mass_flow <= 0.0 || temperature <= PORT_WALL_TEMPERATURE {
        return temperature;
    }
    let per_port = mass_flow / PORTS;
    let ln_viscosity = VISCOSITY_COEFFICIENT.ln() + VISCOSITY_EXPONENT * ln_temperature;
    let ln_reynolds = ln((4.0 / (std::f64::consts::PI * PORT_DIAMETER)) * per_port) - ln_viscosity;
    // turbulent correlation: not below the laminar-turbulent transition
    let ln_reynolds = ln_reynolds.max(2300f64.ln());
    let transfer_units = 0.0483 * 4.0 * PORT_LENGTH / (PRANDTL * PORT_DIAMETER) * exp(REYNOLDS_EXPONENT * ln_reynolds);
    PORT_WALL_TEMPERATURE + (temperature - PORT_WALL_TEMPERATURE) * exp(-transfer_units)
}

/// Heat given to the port walls by `mass` kg of gas cooling from `inlet` to `outlet` K, J.
#[inline]
pub fn heat_loss(mass: f64, inlet: f64, outlet: f64, burned_fraction: f64) -> f64 {
    mass * (gas::enthalpy(inlet, burned_fraction) - gas::enthalpy(outlet, burned_fraction))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ports_cool_blowdown_gas_by_tens_of_kelvin() {
        // rated: about 0.8 kg/s mean exhaust flow per cylinder at 900 K
        let drop = 900.0 - outlet_temperature(900.0, 900f64.ln(), 0.8);
        assert!((20.0..60.0).contains(&drop), "{drop} K");
        // a stronger flow is cooled less (NTU falls as Re^-0.217); no flow, no change
        assert!(900.0 - outlet_temperature(900.0, 900f64.ln(), 3.0) < drop);
        assert_eq!(outlet_temperature(900.0, 900f64.ln(), 0.0), 900.0);
    }

    #[test]
    fn transfer_units_follow_the_correlation_directly() {
        // Nu = 0.0483 Re^0.783 with h = Nu k / d, k = μ cp / Pr, A = π d L per port
        let (temperature, flow) = (850.0f64, 1.2);
        let mu = 3.3e-7 * temperature.powf(0.7);
        let per_port = flow / 2.0;
        let re = 4.0 * per_port / (std::f64::consts::PI * 0.045 * mu);
        let cp = 1150.0;
        let h = 0.0483 * re.powf(0.783) * mu * cp / 0.7 / 0.045;
        let ntu = h * std::f64::consts::PI * 0.045 * 0.25 / (per_port * cp);
        let expected = 420.0 + (temperature - 420.0) * (-ntu).exp();
        assert!((outlet_temperature(temperature, temperature.ln(), flow) - expected).abs() < 1e-9);
    }
}

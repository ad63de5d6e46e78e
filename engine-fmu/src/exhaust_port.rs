//! Heat loss of the exhaust gas in the water-cooled exhaust ports between valve and manifold,
//! which sets the cylinder-outlet temperature the port thermocouple sees. Caton–Heywood pipe
//! correlation for exhaust ports, Nu = 0.0483 Re^0.783 (Caton & Heywood, Int. J. Heat Mass
//! Transfer 24, 1981), applied as a heat exchanger with a wall at constant temperature.

use crate::gas;

/// Two ports per cylinder, each of this hydraulic diameter and length to the cylinder-outlet thermocouple, m.
const PORTS: f64 = 2.0;
const PORT_DIAMETER: f64 = 0.045;
const PORT_LENGTH: f64 = 0.25;
/// Port wall temperature (water-cooled cylinder head), K.
pub const PORT_WALL_TEMPERATURE: f64 = 420.0;
const PRANDTL: f64 = 0.7;

/// Dynamic viscosity of exhaust gas, Pa s (power law through 3.9e-5 at 900 K).
#[inline]
fn viscosity(temperature: f64) -> f64 {
    3.3e-7 * (0.7 * temperature.ln()).exp()
}

/// Temperature, K, of gas that left the cylinder at `temperature` with mass flow `mass_flow`
/// kg/s, after the ports. With h A / (ṁ cp) and Re = 4 ṁ / (π d μ) the number of transfer
/// units is 0.0483 · 4 L / (Pr d) · Re^-0.217, independent of the gas properties but μ.
#[inline]
pub fn outlet_temperature(temperature: f64, mass_flow: f64) -> f64 {
    if mass_flow <= 0.0 || temperature <= PORT_WALL_TEMPERATURE {
        return temperature;
    }
    let per_port = mass_flow / PORTS;
    let reynolds = (4.0 * per_port / (std::f64::consts::PI * PORT_DIAMETER * viscosity(temperature))).max(2300.0);
    let transfer_units = 0.0483 * 4.0 * PORT_LENGTH / (PRANDTL * PORT_DIAMETER) * (-0.217 * reynolds.ln()).exp();
    PORT_WALL_TEMPERATURE + (temperature - PORT_WALL_TEMPERATURE) * (-transfer_units).exp()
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
        let drop = 900.0 - outlet_temperature(900.0, 0.8);
        assert!((20.0..60.0).contains(&drop), "{drop} K");
        // a stronger flow is cooled less (NTU falls as Re^-0.217); no flow, no change
        assert!(900.0 - outlet_temperature(900.0, 3.0) < drop);
        assert_eq!(outlet_temperature(900.0, 0.0), 900.0);
    }
}

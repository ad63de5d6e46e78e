//! The controller as the FMI runtime sees it: reads the engine's outputs, the operator inputs and
//! the parameters, runs the functions of the paper's Figure 12 and writes the engine commands.
//!
//! In now: start and speed governor, base injection map, rail-pressure control. The uniformity
//! functions (speed and exhaust-temperature analysis, misfire handling, fuel compensation and the
//! cylinder-pressure loop) are the controller issue's remaining work; until they are in,
//! `fuel_ratio` stays 1 and `cylinder_status` 0 whatever `strategy` says.

use fmi_export::{Logger, Model, Status};
use serde::{Deserialize, Serialize};
use signals::controller::{ports, ControllerPorts};
use signals::cylinders::CYLINDERS;
use signals::{Interface, Values};

use crate::governor::{Governor, GovernorInputs, GovernorSettings, Phase};
use crate::injection_map::{pulse_spectrum, rail_setpoint, MapSettings};
use crate::rail_control::RailControl;

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct ControllerModel {
    governor: Governor,
    rail: RailControl,
}

fn governor_settings<'a>(v: &'a Values, p: &ControllerPorts) -> GovernorSettings<'a> {
    let q = &p.parameters;
    let bore = v.real(p.bore);
    GovernorSettings {
        fuel_start_speed: v.real(q.fuel_start_speed),
        starter_release_speed: v.real(q.starter_release_speed),
        idle_speed: v.real(q.idle_speed),
        idle_hold_time: v.real(q.idle_hold_time),
        speed_ramp_rate: v.real(q.speed_ramp_rate),
        start_fuel: v.real(q.start_fuel),
        gain: v.real(q.governor_gain),
        integral_time: v.real(q.governor_integral_time),
        derivative_time: v.real(q.governor_derivative_time),
        smoke_lambda: v.real(q.smoke_lambda),
        volumetric_efficiency: v.real(q.volumetric_efficiency),
        displacement: std::f64::consts::PI / 4.0 * bore * bore * v.real(p.stroke),
        full_load_speed: v.reals(q.full_load_speed),
        full_load_fuel: v.reals(q.full_load_fuel),
    }
}

fn map_settings<'a>(v: &'a Values, p: &ControllerPorts) -> MapSettings<'a> {
    let q = &p.parameters;
    MapSettings {
        map_fuel: v.reals(q.map_fuel),
        map_main_soi: v.reals(q.map_main_soi),
        map_rail_pressure: v.reals(q.map_rail_pressure),
        pilot_fuel: v.real(q.pilot_fuel),
        pilot_advance: v.real(q.pilot_advance),
        post_fuel: v.real(q.post_fuel),
        post_delay: v.real(q.post_delay),
        injector_nominal_flow: v.real(q.injector_nominal_flow),
        injector_dead_time: v.real(q.injector_dead_time),
    }
}

/// Tables must rise along their breakpoints for interpolation to mean anything.
fn check_tables(v: &Values, p: &ControllerPorts) -> Result<(), String> {
    let q = &p.parameters;
    for (name, port) in [("map_fuel", q.map_fuel), ("full_load_speed", q.full_load_speed)] {
        if v.reals(port).windows(2).any(|w| w[1] < w[0]) {
            return Err(format!("the breakpoints of {name} must not decrease"));
        }
    }
    Ok(())
}

impl ControllerModel {
    fn control(&mut self, v: &mut Values, time: f64, step: f64, log: &Logger) {
        let p = ports();
        let phase_before = self.governor.phase;
        let inputs = GovernorInputs {
            time,
            step,
            speed: v.real(p.engine_speed),
            start_request: v.boolean(p.start_request),
            speed_setpoint: v.real(p.speed_setpoint),
            boost_pressure: v.real(p.boost_pressure),
            boost_temperature: v.real(p.boost_temperature),
        };
        let governed = self.governor.step(&governor_settings(v, p), &inputs);
        if self.governor.phase != phase_before && log.wants(Status::Ok, "logEvents") {
            log.info("logEvents", &format!("t = {time:.4} s: governor {:?} -> {:?}", phase_before, self.governor.phase));
        }

        let map = map_settings(v, p);
        let rail_pressure = v.real(p.rail_pressure);
        let boost = v.real(p.boost_pressure);
        let q = &p.parameters;
        let pump = match self.governor.phase {
            Phase::Stopped => 0.0,
            _ => self.rail.step(rail_setpoint(&map, governed.fuel), rail_pressure, v.real(q.rail_gain), v.real(q.rail_integral_time), step),
        };
        let mut soi = [[0.0; CYLINDERS]; 3];
        let mut duration = [[0.0; CYLINDERS]; 3];
        for k in 0..CYLINDERS {
            let ratio = v.reals(p.fuel_ratio)[k];
            let spectrum = pulse_spectrum(&map, governed.fuel, governed.fuel * ratio, rail_pressure, boost);
            for i in 0..3 {
                soi[i][k] = spectrum.soi[i];
                duration[i][k] = spectrum.duration[i];
            }
        }
        v.reals_mut(p.pilot_soi).copy_from_slice(&soi[0]);
        v.reals_mut(p.main_soi).copy_from_slice(&soi[1]);
        v.reals_mut(p.post_soi).copy_from_slice(&soi[2]);
        v.reals_mut(p.pilot_duration).copy_from_slice(&duration[0]);
        v.reals_mut(p.main_duration).copy_from_slice(&duration[1]);
        v.reals_mut(p.post_duration).copy_from_slice(&duration[2]);
        v.set_boolean(p.starter_on, governed.starter_on);
        v.set_real(p.rail_pump_command, pump);
    }
}

impl Model for ControllerModel {
    fn interface() -> &'static Interface {
        signals::controller::interface()
    }

    fn instantiate(_values: &Values) -> Self {
        ControllerModel::default()
    }

    fn initialize(&mut self, values: &mut Values, start_time: f64, log: &Logger) -> Result<Status, String> {
        check_tables(values, ports())?;
        *self = ControllerModel::default();
        // commands for the state at the start, so the engine's first step already gets them
        self.control(values, start_time, 0.0, log);
        Ok(Status::Ok)
    }

    fn do_step(&mut self, values: &mut Values, time: f64, step: f64, log: &Logger) -> Result<Status, String> {
        check_tables(values, ports())?;
        self.control(values, time + step, step, log);
        Ok(Status::Ok)
    }
}

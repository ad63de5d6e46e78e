//! The interface of the CUC controller FMU `CUC_Controller`: it reads every engine output and
//! its two operator inputs, and commands every engine input the engine-control unit owns.

use std::sync::OnceLock;

use crate::controller_parameters::{
    add_parameters, ParameterPorts, PRESSURE_PHASING_BAND, PRESSURE_START_BAND_HALF_LOAD,
};
use crate::engine;
use crate::interface::{Interface, InterfaceBuilder, ModelInfo, Port};
use crate::signal::{Causality, Signal};
use crate::units::*;

pub const SPEED_SETPOINT: Signal =
    Signal::real("speed_setpoint", RADIAN_PER_SECOND, engine::RATED_SPEED, "Engine speed demanded by the operator")
        .range(0.0, 220.0);
pub const START_REQUEST: Signal =
    Signal::boolean("start_request", false, "Operator's start request: true starts the engine and keeps it running");

pub const FUEL_RATIO: Signal = Signal::real(
    "fuel_ratio",
    ONE,
    1.0,
    "Fuel compensation ratio of cylinder {cyl} on the base quantity (1 none, 0 cylinder shut off)",
)
.per_cylinder();
pub const CYLINDER_STATUS: Signal = Signal::integer(
    "cylinder_status",
    0,
    "Status of cylinder {cyl}: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder's work as the crank speed sees it (weighted down)",
)
.per_cylinder();
pub const ALARM: Signal = Signal::boolean("alarm", false, "More misfiring cylinders than the alarm limit");
pub const SHUTDOWN: Signal =
    Signal::boolean("shutdown", false, "More misfiring cylinders than the shutdown limit: all injection stopped");
pub const SPEED_CV: Signal = Signal::real(
    "speed_cv",
    ONE,
    0.0,
    "Non-uniformity of the cylinders' work as the crank speed's half orders 0.5..4.5 see it over the last analysis interval: the coefficient of variation of the work pattern estimated from them, scaled to all 19 patterns (0 while the speed stage has no estimate)",
);
pub const SPEED_ORDER: Signal = Signal::real(
    "speed_order",
    ONE,
    0.0,
    "The relative crank speed's half-order coefficients over the last analysis interval (tooth speed over its 720 deg mean, less 1, Fourier over the cycle's crank angle), component {i}: 1 and 2 the cosine and sine part of order 0.5 per revolution, 3 and 4 of order 1.5, up to 9 and 10 of order 4.5",
)
.table(&[0.0; 10]);
pub const SPEED_ORDER_ERROR: Signal = Signal::real(
    "speed_order_error",
    ONE,
    0.0,
    "Standard error of speed_order[{i}] from the spread of its 8-cycle block means",
)
.table(&[0.0; 10]);
pub const WORK_ESTIMATE: Signal = Signal::real(
    "work_estimate",
    ONE,
    0.0,
    "Strategy 1's estimate at its last step of the relative work excess of cylinder {cyl} (speed stage fused with the exhaust temperatures)",
)
.per_cylinder();
pub const SPEED_WORK_ESTIMATE: Signal = Signal::real(
    "speed_work_estimate",
    ONE,
    0.0,
    "The relative work excess of cylinder {cyl} that the crank speed's half orders alone imply over the last analysis interval (their speed_cv)",
)
.per_cylinder();
pub const PRESSURE_GAIN_ESTIMATE: Signal = Signal::real(
    "pressure_gain_estimate",
    ONE,
    1.0,
    "Strategy 2's estimate of the gain of cylinder {cyl}'s pressure sensor relative to the mean of the sensors",
)
.per_cylinder();
pub const PRESSURE_TDC_ESTIMATE: Signal = Signal::real(
    "pressure_tdc_estimate",
    RADIAN,
    0.0,
    "Strategy 2's estimate of where cylinder {cyl}'s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)",
)
.per_cylinder();
pub const PRESSURE_IMEP_ESTIMATE: Signal = Signal::real(
    "pressure_imep_estimate",
    PASCAL,
    0.0,
    "Strategy 2's IMEP of cylinder {cyl} over its last interval, from the pressure trace with its TDC and gain corrected",
)
.per_cylinder();
pub const SPEED_SIGNIFICANCE: Signal = Signal::real(
    "speed_significance",
    ONE,
    0.0,
    "How far the crank speed's half orders stood from a balanced engine's over the last analysis interval, against the noise of a balanced engine built to the tolerances: the whitened squared deviation per component (about 1 on such an engine)",
);
pub const FUEL_DEMAND: Signal = Signal::real(
    "fuel_demand",
    KILOGRAM,
    0.0,
    "Fuel per cylinder and cycle demanded by the governor (before the ratios)",
);

pub const STRATEGY: Signal = Signal::integer(
    "strategy",
    1,
    "Control strategy: 0 open loop (base map and governor), 1 exhaust temperature and instantaneous speed, 2 cylinder pressure",
)
.range(0.0, 2.0);
pub const BORE: Signal =
    Signal::real("bore", METRE, 0.170, "Cylinder bore, for IMEP from cylinder pressure").range(0.05, 0.5);
pub const STROKE: Signal =
    Signal::real("stroke", METRE, 0.215, "Piston stroke, for IMEP from cylinder pressure").range(0.05, 0.6);
pub const CONNECTING_ROD_RATIO: Signal = Signal::real(
    "connecting_rod_ratio",
    ONE,
    0.25,
    "Crank radius over connecting-rod length, for IMEP from cylinder pressure",
)
.range(0.15, 0.4);
pub const TASK_PERIOD: Signal = Signal::real(
    "task_period",
    SECOND,
    1e-3,
    "Period of the controller's base task, as an engine-control unit's 1 ms task: governor, injection map, rail control, exhaust-temperature analysis, misfire handling and compensation run at the first communication point at or after each period (at every point when the communication step is longer), while crank speed and angle are sampled at every communication point. 0: the task runs at every communication point",
)
.range(0.0, 0.1);

/// Engine inputs that come from the rest of the system, not from the engine-control unit.
const NOT_COMMANDED: [&str; 3] = ["load_torque", "ambient_temperature", "coolant_temperature"];

/// The controller's ports into its [`crate::Values`]: the engine's outputs as its inputs,
/// the engine's commanded inputs as its outputs.
#[derive(Debug, Clone, Copy)]
pub struct ControllerPorts {
    pub exhaust_temperature_sensor: Port,
    pub cylinder_pressure: Port,
    pub engine_speed: Port,
    pub crank_speed: Port,
    pub crank_angle: Port,
    pub turbo_speed_a: Port,
    pub turbo_speed_b: Port,
    pub boost_pressure: Port,
    pub boost_temperature: Port,
    pub rail_pressure: Port,
    pub brake_power: Port,
    pub brake_torque: Port,
    pub exhaust_pressure_a: Port,
    pub exhaust_pressure_b: Port,
    pub turbine_inlet_temperature_a: Port,
    pub turbine_inlet_temperature_b: Port,
    pub fuel_mass_flow: Port,
    pub air_mass_flow: Port,
    pub speed_setpoint: Port,
    pub start_request: Port,

    pub pilot_soi: Port,
    pub main_soi: Port,
    pub post_soi: Port,
    pub pilot_duration: Port,
    pub main_duration: Port,
    pub post_duration: Port,
    pub starter_on: Port,
    pub rail_pump_command: Port,
    pub fuel_ratio: Port,
    pub cylinder_status: Port,
    pub alarm: Port,
    pub shutdown: Port,
    pub speed_cv: Port,

    pub strategy: Port,
    pub bore: Port,
    pub stroke: Port,
    pub connecting_rod_ratio: Port,
    pub parameters: ParameterPorts,
    pub task_period: Port,
    pub fuel_demand: Port,
    pub speed_order: Port,
    pub speed_order_error: Port,
    pub work_estimate: Port,
    pub speed_work_estimate: Port,
    pub pressure_gain_estimate: Port,
    pub pressure_tdc_estimate: Port,
    pub pressure_imep_estimate: Port,
    pub speed_significance: Port,
    /// parameters appended after the locals, so no value reference before them moves
    pub pressure_phasing_band: Port,
    pub pressure_start_band_half_load: Port,
}

pub const MODEL_INFO: ModelInfo = ModelInfo {
    model_name: "CUC_Controller",
    model_identifier: "CUC_Controller",
    description: "Cylinder uniformity controller of the CHD622V20: governor, injection map, rail pressure, exhaust-temperature uniformity loop, misfire handling, cylinder-pressure baseline",
    log_categories: &[("logEvents", "Controller events: start phases, sensor failures, misfires, alarms")],
    default_step_size: 1e-4,
    default_stop_time: 10.0,
};

fn build() -> (Interface, ControllerPorts) {
    let mut b = InterfaceBuilder::new(MODEL_INFO);
    let input = Causality::Input;
    let output = Causality::Output;
    // The engine's outputs, in the engine's order, become the controller's inputs.
    let engine_outputs: Vec<Port> = engine::OUTPUTS.iter().map(|s| b.add(*s, input)).collect();
    let speed_setpoint = b.add(SPEED_SETPOINT, input);
    let start_request = b.add(START_REQUEST, input);
    let commands: Vec<Port> =
        engine::INPUTS.iter().filter(|s| !NOT_COMMANDED.contains(&s.name)).map(|s| b.add(*s, output)).collect();
    let e = &engine_outputs;
    let c = &commands;
    let ports = ControllerPorts {
        exhaust_temperature_sensor: e[0],
        cylinder_pressure: e[1],
        engine_speed: e[2],
        crank_speed: e[3],
        crank_angle: e[4],
        turbo_speed_a: e[5],
        turbo_speed_b: e[6],
        boost_pressure: e[7],
        boost_temperature: e[8],
        rail_pressure: e[9],
        brake_power: e[10],
        brake_torque: e[11],
        exhaust_pressure_a: e[12],
        exhaust_pressure_b: e[13],
        turbine_inlet_temperature_a: e[14],
        turbine_inlet_temperature_b: e[15],
        fuel_mass_flow: e[16],
        air_mass_flow: e[17],
        speed_setpoint,
        start_request,
        pilot_soi: c[0],
        main_soi: c[1],
        post_soi: c[2],
        pilot_duration: c[3],
        main_duration: c[4],
        post_duration: c[5],
        starter_on: c[6],
        rail_pump_command: c[7],
        fuel_ratio: b.add(FUEL_RATIO, output),
        cylinder_status: b.add(CYLINDER_STATUS, output),
        alarm: b.add(ALARM, output),
        shutdown: b.add(SHUTDOWN, output),
        speed_cv: b.add(SPEED_CV, output),
        strategy: b.add(STRATEGY, Causality::Parameter),
        bore: b.add_fixed(BORE),
        stroke: b.add_fixed(STROKE),
        connecting_rod_ratio: b.add_fixed(CONNECTING_ROD_RATIO),
        parameters: add_parameters(&mut b),
        // last, so the value references before it stay as they were
        task_period: b.add_fixed(TASK_PERIOD),
        fuel_demand: b.add(FUEL_DEMAND, Causality::Local),
        speed_order: b.add(SPEED_ORDER, Causality::Local),
        speed_order_error: b.add(SPEED_ORDER_ERROR, Causality::Local),
        work_estimate: b.add(WORK_ESTIMATE, Causality::Local),
        speed_work_estimate: b.add(SPEED_WORK_ESTIMATE, Causality::Local),
        pressure_gain_estimate: b.add(PRESSURE_GAIN_ESTIMATE, Causality::Local),
        pressure_tdc_estimate: b.add(PRESSURE_TDC_ESTIMATE, Causality::Local),
        pressure_imep_estimate: b.add(PRESSURE_IMEP_ESTIMATE, Causality::Local),
        speed_significance: b.add(SPEED_SIGNIFICANCE, Causality::Local),
        pressure_phasing_band: b.add(PRESSURE_PHASING_BAND, Causality::Parameter),
        pressure_start_band_half_load: b.add(PRESSURE_START_BAND_HALF_LOAD, Causality::Parameter),
    };
    (b.build(), ports)
}

fn table() -> &'static (Interface, ControllerPorts) {
    static TABLE: OnceLock<(Interface, ControllerPorts)> = OnceLock::new();
    TABLE.get_or_init(build)
}

/// The controller FMU's interface (built once per process, immutable).
pub fn interface() -> &'static Interface {
    &table().0
}

/// The controller's ports into its [`crate::Values`].
pub fn ports() -> &'static ControllerPorts {
    &table().1
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::signal::Causality;

    #[test]
    fn reads_every_engine_output_and_commands_its_ecu_inputs() {
        let ctrl = interface();
        let eng = engine::interface();
        for v in eng.variables.iter().filter(|v| v.causality == Causality::Output) {
            let c = ctrl.by_name(&v.name).expect(&v.name);
            assert_eq!(c.causality, Causality::Input, "{}", v.name);
            assert_eq!(c.var_type(), v.var_type());
        }
        let commanded: Vec<_> = eng
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .filter_map(|v| ctrl.by_name(&v.name).map(|c| (v, c)))
            .collect();
        assert_eq!(commanded.len(), 122);
        assert!(commanded.iter().all(|(_, c)| c.causality == Causality::Output));
        for name in NOT_COMMANDED {
            assert!(ctrl.by_name(name).is_none());
        }
        let inputs = ctrl.variables.iter().filter(|v| v.causality == Causality::Input).count();
        assert_eq!(inputs, 58);
    }
}

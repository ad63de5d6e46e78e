//! The CUC controller's parameters: thresholds, limits, gains and table values, each with its
//! documented default (the calibration for the CHD622V20 plant at 1500 r/min), grouped by the
//! controller function (paper Figure 12) that uses them.

use crate::interface::{InterfaceBuilder, Port};
use crate::signal::{Causality, Signal};
use crate::units::*;

use crate::rating::{self, RPM};
const DEG: f64 = std::f64::consts::PI / 180.0;

// ---- start and speed governor ----------------------------------------------------------------

pub const FUEL_START_SPEED: Signal =
    Signal::real("fuel_start_speed", RADIAN_PER_SECOND, 150.0 * RPM, "Cranking speed at which injection begins")
        .range(0.0, 100.0);
pub const STARTER_RELEASE_SPEED: Signal = Signal::real(
    "starter_release_speed",
    RADIAN_PER_SECOND,
    280.0 * RPM,
    "Speed above which the starter is disengaged during the start",
)
.range(0.0, 100.0);
pub const IDLE_SPEED: Signal =
    Signal::real("idle_speed", RADIAN_PER_SECOND, rating::IDLE_SPEED, "Idle speed; reaching it ends the start")
        .range(10.0, 150.0);
pub const IDLE_HOLD_TIME: Signal = Signal::real(
    "idle_hold_time",
    SECOND,
    10.0,
    "Time the engine is held at idle after a start before it follows speed_setpoint",
)
.range(0.0, 3600.0);
pub const SPEED_RAMP_RATE: Signal = Signal::real(
    "speed_ramp_rate",
    RADIAN_PER_SECOND_SQUARED,
    100.0 * RPM,
    "Largest rate of change of the governor's speed reference",
)
.range(0.1, 1000.0);
pub const START_FUEL: Signal =
    Signal::real("start_fuel", KILOGRAM, 0.15e-3, "Fuel per cylinder and cycle while starting").range(0.0, 1.5e-3);
pub const GOVERNOR_GAIN: Signal = Signal::real(
    "governor_gain",
    KILOGRAM,
    10.0e-3,
    "Governor proportional gain: fuel per cylinder and cycle per unit of relative speed error",
)
.range(0.0, 0.1);
pub const GOVERNOR_INTEGRAL_TIME: Signal =
    Signal::real("governor_integral_time", SECOND, 0.8, "Governor integral time").range(1e-3, 100.0);
pub const GOVERNOR_DERIVATIVE_TIME: Signal =
    Signal::real("governor_derivative_time", SECOND, 0.08, "Governor derivative time (on the measured speed)")
        .range(0.0, 10.0);
pub const SMOKE_LAMBDA: Signal =
    Signal::real("smoke_lambda", ONE, 1.35, "Smallest air excess ratio the boost-pressure smoke limiter allows")
        .range(1.0, 5.0);
pub const VOLUMETRIC_EFFICIENCY: Signal = Signal::real(
    "volumetric_efficiency",
    ONE,
    0.95,
    "Volumetric efficiency the smoke limiter assumes for the trapped air from boost pressure and temperature",
)
.range(0.3, 1.2);
pub const FULL_LOAD_SPEED: Signal =
    Signal::real("full_load_speed", RADIAN_PER_SECOND, 0.0, "Torque curve: speed of breakpoint {i}")
        .table(&[600.0 * RPM, 1000.0 * RPM, 1300.0 * RPM, 1500.0 * RPM, 1800.0 * RPM])
        .range(0.0, 250.0);
pub const FULL_LOAD_FUEL: Signal = Signal::real(
    "full_load_fuel",
    KILOGRAM,
    0.0,
    "Torque curve: largest fuel per cylinder and cycle at breakpoint {i}",
)
.table(&[0.45e-3, 0.75e-3, 0.88e-3, 0.90e-3, 0.80e-3])
.range(0.0, 1.5e-3);

// ---- base injection pulse spectrum ------------------------------------------------------------

pub const MAP_FUEL: Signal =
    Signal::real("map_fuel", KILOGRAM, 0.0, "Injection map: fuel per cylinder and cycle at breakpoint {i}")
        .table(&[0.0, 0.10e-3, 0.22e-3, 0.40e-3, 0.59e-3, 0.79e-3])
        .range(0.0, 1.5e-3);
pub const MAP_MAIN_SOI: Signal =
    Signal::real("map_main_soi", RADIAN, 0.0, "Injection map: main start of injection before TDC at breakpoint {i}")
        .table(&[4.0 * DEG, 4.0 * DEG, 2.0 * DEG, -4.0 * DEG, -DEG, 0.0 * DEG])
        .range(-30.0 * DEG, 40.0 * DEG);
pub const MAP_RAIL_PRESSURE: Signal =
    Signal::real("map_rail_pressure", PASCAL, 0.0, "Injection map: rail pressure set point at breakpoint {i}")
        .table(&[800e5, 1000e5, 1400e5, 1500e5, 1900e5, 2300e5])
        .range(100e5, 2500e5);
pub const PILOT_FUEL: Signal =
    Signal::real("pilot_fuel", KILOGRAM, 25.0e-6, "Pilot injection quantity per cylinder and cycle").range(0.0, 0.2e-3);
pub const PILOT_ADVANCE: Signal =
    Signal::real("pilot_advance", RADIAN, 14.0 * DEG, "Crank angle from the pilot's start of injection to the main's")
        .range(0.0, 60.0 * DEG);
pub const POST_FUEL: Signal =
    Signal::real("post_fuel", KILOGRAM, 0.0, "Post injection quantity per cylinder and cycle").range(0.0, 0.2e-3);
pub const POST_DELAY: Signal =
    Signal::real("post_delay", RADIAN, 30.0 * DEG, "Crank angle from the main's start of injection to the post's")
        .range(0.0, 90.0 * DEG);
pub const INJECTOR_NOMINAL_FLOW: Signal = Signal::real(
    "injector_nominal_flow",
    KILOGRAM_PER_SECOND,
    0.180,
    "Nominal injector characteristic, the injector data sheet's: needle-open flow at 1000 bar across the nozzle (flow grows with its square root)",
)
.range(0.01, 2.0);
pub const INJECTOR_DEAD_TIME: Signal =
    Signal::real("injector_dead_time", SECOND, 0.1e-3, "Nominal energizing time that lifts no needle").range(0.0, 1e-3);

// ---- rail-pressure control --------------------------------------------------------------------

pub const RAIL_GAIN: Signal =
    Signal::real("rail_gain", ONE, 2.0, "Rail-pressure loop: pump command per unit of relative pressure error")
        .range(0.0, 100.0);
pub const RAIL_INTEGRAL_TIME: Signal =
    Signal::real("rail_integral_time", SECOND, 0.3, "Rail-pressure loop integral time").range(1e-3, 100.0);

// ---- instantaneous-speed analysis --------------------------------------------------------------

pub const SPEED_CV_BAND: Signal = Signal::real(
    "speed_cv_band",
    ONE,
    0.004,
    "Band of speed_cv: non-uniformity beyond it starts the fuel compensation",
)
.range(0.0, 10.0);
pub const WORK_CV_BAND: Signal = Signal::real(
    "work_cv_band",
    ONE,
    0.005,
    "Band of the cylinders' work spread as strategy 1's speed stage and temperatures estimate it together: beyond it the fuel compensation starts even while speed_cv is within its band",
)
.range(0.0, 1.0);
pub const SPEED_STAGE: Signal = Signal::boolean(
    "speed_stage",
    true,
    "Strategy 1's instantaneous-speed stage: the cylinders' work from the crank speed's half orders, fused with the exhaust temperatures (false: the exhaust-temperature loop alone)",
);
pub const WORK_PER_FUEL_RATIO: Signal = Signal::real(
    "work_per_fuel_ratio",
    ONE,
    0.9,
    "Relative work a cylinder gains per unit of fuel ratio, as strategy 1 takes it until its own steps have identified it from the crank speed: the marginal efficiency of a longer injection against the mean's (the added fuel burns last, at a lower expansion ratio)",
)
.range(0.3, 1.5);
pub const THERMOCOUPLE_PLAUSIBILITY_LIMIT: Signal = Signal::real(
    "thermocouple_plausibility_limit",
    KELVIN,
    20.0,
    "A thermocouple whose reading departs further than this from what its cylinder's work estimate implies, and without which the speed and temperatures are explained 100 times better, is reported (cylinder_status 3) and weighted down (an extra variance of 100 times this limit squared)",
)
.range(1.0, 500.0);
pub const REGULATION_BAND: Signal = Signal::real(
    "regulation_band",
    ONE,
    0.01,
    "Relative speed deviation from the governor's reference beyond which compensation is held off",
)
.range(0.0, 1.0);

// ---- exhaust-temperature analysis and misfire -------------------------------------------------

pub const EXHAUST_VALID_DELAY: Signal = Signal::real(
    "exhaust_valid_delay",
    SECOND,
    10.0,
    "Running time after the start (or a warm start) before exhaust temperatures are used",
)
.range(0.0, 3600.0);
pub const SENSOR_MINIMUM: Signal =
    Signal::real("sensor_minimum", KELVIN, 100.0, "Lowest plausible exhaust thermocouple reading").range(0.0, 2000.0);
pub const SENSOR_MAXIMUM: Signal =
    Signal::real("sensor_maximum", KELVIN, 1400.0, "Highest plausible exhaust thermocouple reading").range(0.0, 2000.0);
pub const MISFIRE_TEMPERATURE_DROP: Signal = Signal::real(
    "misfire_temperature_drop",
    KELVIN,
    100.0,
    "A cylinder reading this much below the mean of the others is misfiring",
)
.range(1.0, 1000.0);
pub const MISFIRE_ALARM_LIMIT: Signal =
    Signal::integer("misfire_alarm_limit", 1, "More misfiring cylinders than this raise alarm").range(0.0, 20.0);
pub const MISFIRE_SHUTDOWN_LIMIT: Signal = Signal::integer(
    "misfire_shutdown_limit",
    4,
    "More misfiring cylinders than this raise shutdown and stop all injection",
)
.range(0.0, 20.0);

// ---- fuel compensation ------------------------------------------------------------------------

pub const COMPENSATION_INTERVAL: Signal = Signal::real(
    "compensation_interval",
    SECOND,
    8.0,
    "Time between exhaust-temperature compensation steps (the thermocouples settle in between)",
)
.range(0.1, 3600.0);
pub const COMPENSATION_GAIN: Signal =
    Signal::real("compensation_gain", ONE, 0.7, "Fraction of the estimated fuel error corrected per compensation step")
        .range(0.0, 2.0);
pub const COMPENSATION_MAX_STEP: Signal =
    Signal::real("compensation_max_step", ONE, 0.03, "Largest change of a fuel ratio per step").range(0.0, 1.0);
pub const COMPENSATION_MAX_DEVIATION: Signal =
    Signal::real("compensation_max_deviation", ONE, 0.15, "Largest distance of a fuel ratio from 1").range(0.0, 1.0);
pub const COMPENSATION_LIMIT: Signal = Signal::integer(
    "compensation_limit",
    10,
    "Compensation counter: steps without improving uniformity after which adjusting stops",
)
.range(0.0, 10000.0);
pub const TEMPERATURE_FUEL_SENSITIVITY: Signal = Signal::real(
    "temperature_fuel_sensitivity",
    ONE,
    1.0,
    "Relative exhaust temperature rise over the charge air per relative fuel change of one cylinder",
)
.range(0.05, 10.0);
pub const COMPENSATION_TEMPERATURE_OFFSET: Signal = Signal::real(
    "compensation_temperature_offset",
    KELVIN,
    0.0,
    "Exhaust temperature a compensated cylinder is to end below the mean per unit of fuel-ratio reduction, at map_fuel breakpoint {i}: shortening an injection removes late-burning fuel, which heats the exhaust more per unit of work than an injector's flow error, so equal IMEP, not equal temperature, is the target",
)
.table(&[0.0, 0.0, 20.0, 80.0, 115.0, 165.0]);
pub const TEMPERATURE_DEAD_BAND: Signal = Signal::real(
    "temperature_dead_band",
    KELVIN,
    0.3,
    "Exhaust temperature deviation below which a cylinder is not compensated",
)
.range(0.0, 100.0);
pub const PRESSURE_INTERVAL: Signal = Signal::real(
    "pressure_interval",
    SECOND,
    4.0,
    "Time between cylinder-pressure loop steps (IMEP averaged in between)",
)
.range(0.01, 3600.0);
pub const PRESSURE_GAIN: Signal = Signal::real(
    "pressure_gain",
    ONE,
    0.5,
    "Fraction of each cylinder's relative IMEP deviation corrected per pressure-loop step",
)
.range(0.0, 2.0);
pub const PRESSURE_DEAD_BAND: Signal =
    Signal::real("pressure_dead_band", ONE, 2e-4, "Relative IMEP deviation below which a cylinder is not compensated")
        .range(0.0, 1.0);
pub const PRESSURE_START_BAND: Signal = Signal::real(
    "pressure_start_band",
    ONE,
    3e-3,
    "CV of the IMEP readings at or below which the pressure loop, once calibrated, leaves the ratios and trims alone at quarter load and below: the readings' own accuracy (their calibration and the ring's tooth errors, 0.09-0.13 % rms on uniform engines at 25 % load, where the type's own spread is least); two intervals in a row above it, or one above four times it, start the loop for good; between quarter and half load the band runs linearly to pressure_start_band_half_load (both 0: start at once)",
)
.range(0.0, 1.0);
pub const PRESSURE_START_BAND_HALF_LOAD: Signal = Signal::real(
    "pressure_start_band_half_load",
    ONE,
    2e-3,
    "pressure_start_band from half load up (the governor's fuel demand at or above the type's half-load demand): the readings' errors there, 0.05-0.10 % rms on uniform engines, stay below the type's own spread (0.10-0.13 %), so a start on them costs a uniform engine little",
)
.range(0.0, 1.0);

// ---- cylinder-pressure loop: trace analysis and timing (strategy 2) ---------------------------

pub const PRESSURE_COMPRESSION_RATIO: Signal = Signal::real(
    "pressure_compression_ratio",
    ONE,
    15.0,
    "Nominal compression ratio of the cylinder volume the pressure loop fits the compression polytrope on",
)
.range(5.0, 30.0);
pub const PRESSURE_PEG_WINDOW: Signal = Signal::real(
    "pressure_peg_window",
    RADIAN,
    10.0 * DEG,
    "Half width about BDC before compression in which each pressure sensor is pegged against boost_pressure",
)
.range(0.0, 45.0 * DEG);
pub const PRESSURE_FIT_START: Signal = Signal::real(
    "pressure_fit_start",
    RADIAN,
    140.0 * DEG,
    "Start of the compression window of the polytropic TDC and gain fit, before TDC (after inlet closing)",
)
.range(10.0 * DEG, 180.0 * DEG);
pub const PRESSURE_FIT_END: Signal = Signal::real(
    "pressure_fit_end",
    RADIAN,
    25.0 * DEG,
    "End of the compression window of the polytropic fit, before TDC (before the pilot injection)",
)
.range(5.0 * DEG, 90.0 * DEG);
pub const PRESSURE_TIMING_GAIN: Signal = Signal::real(
    "pressure_timing_gain",
    ONE,
    0.5,
    "Fraction of each cylinder's CA50 deviation from the mean corrected per pressure-loop step by its injection-timing trim (0: no trims)",
)
.range(0.0, 2.0);
pub const PRESSURE_MAX_TRIM: Signal = Signal::real(
    "pressure_max_trim",
    RADIAN,
    2.0 * DEG,
    "Largest injection-timing trim of a cylinder (all its pulses) the pressure loop applies",
)
.range(0.0, 10.0 * DEG);
pub const PRESSURE_PHASING_SCALE: Signal = Signal::real(
    "pressure_phasing_scale",
    RADIAN,
    1.0 * DEG,
    "Standard deviation of CA50 the pressure loop's uniformity measure counts as much as 1 % CV of IMEP",
)
.range(1e-3 * DEG, 100.0 * DEG);
pub const PRESSURE_PHASING_BAND: Signal = Signal::real(
    "pressure_phasing_band",
    RADIAN,
    0.2 * DEG,
    "Standard deviation of the CA50 readings at or below which the pressure loop's injection-timing trims wait for the IMEP readings to start the loop: the readings of uniform engines (0.04-0.14 deg, the type's own spread) against those of TDC errors (0.23-0.44 deg at 0.3 deg tolerance); two intervals in a row above it move the trims alone, the fuel ratios waiting for the start band (pressure_start_band, pressure_start_band_half_load; 0: the trims always wait)",
)
.range(0.0, 10.0 * DEG);
pub const PRESSURE_CONDITION_LIMIT: Signal = Signal::real(
    "pressure_condition_limit",
    ONE,
    1e8,
    "Largest condition number of a cylinder's scaled normal equations at which its polytropic fit is used",
)
.range(1.0, 1e15);
pub const PRESSURE_TDC_CORRECTION: Signal = Signal::real(
    "pressure_tdc_correction",
    ONE,
    1.0,
    "Share of each cylinder's TDC shift from the compression fit (less the cylinders' mean) the pressure loop corrects its IMEP and CA50 by",
)
.range(0.0, 1.0);
pub const PRESSURE_GAIN_CORRECTION: Signal = Signal::real(
    "pressure_gain_correction",
    ONE,
    1.0,
    "Share of each pressure sensor's relative gain error from the compression fit the pressure loop corrects its IMEP by",
)
.range(0.0, 1.0);
pub const PRESSURE_CUT_CYCLES: Signal = Signal::integer(
    "pressure_cut_cycles",
    2,
    "Motored cycles of each cylinder's cut-out (in turn, once the pressure loop starts, its fuel shared by the others), from which its TDC and sensor gain are fitted (0: from the firing compression stroke instead)",
)
.range(0.0, 100.0);
pub const PRESSURE_CUT_SPACING: Signal = Signal::real(
    "pressure_cut_spacing",
    SECOND,
    1.0,
    "Time between the pressure loop's cylinder cut-outs (the exhaust thermocouples recover, so no misfire is flagged)",
)
.range(0.0, 3600.0);
pub const PRESSURE_MOTORED_WINDOW: Signal = Signal::real(
    "pressure_motored_window",
    RADIAN,
    100.0 * DEG,
    "Half width about TDC of the window of the polytropic fit of a cut-out cylinder's motored cycles",
)
.range(10.0 * DEG, 140.0 * DEG);
pub const PRESSURE_CHARGE_PATTERN: Signal = Signal::boolean(
    "pressure_charge_pattern",
    true,
    "Refer the pressure sensors' relative gains to the engine type's pattern of trapped pressure across the cylinders (ECU calibration by fuel demand, recorded on balanced engines); off: to the mean of the cylinders",
);

/// Ports of the parameters in the controller's values.
#[derive(Debug, Clone, Copy)]
pub struct ParameterPorts {
    pub fuel_start_speed: Port,
    pub starter_release_speed: Port,
    pub idle_speed: Port,
    pub idle_hold_time: Port,
    pub speed_ramp_rate: Port,
    pub start_fuel: Port,
    pub governor_gain: Port,
    pub governor_integral_time: Port,
    pub governor_derivative_time: Port,
    pub smoke_lambda: Port,
    pub volumetric_efficiency: Port,
    pub full_load_speed: Port,
    pub full_load_fuel: Port,
    pub map_fuel: Port,
    pub map_main_soi: Port,
    pub map_rail_pressure: Port,
    pub pilot_fuel: Port,
    pub pilot_advance: Port,
    pub post_fuel: Port,
    pub post_delay: Port,
    pub injector_nominal_flow: Port,
    pub injector_dead_time: Port,
    pub rail_gain: Port,
    pub rail_integral_time: Port,
    pub speed_cv_band: Port,
    pub speed_stage: Port,
    pub work_cv_band: Port,
    pub thermocouple_plausibility_limit: Port,
    pub work_per_fuel_ratio: Port,
    pub regulation_band: Port,
    pub exhaust_valid_delay: Port,
    pub sensor_minimum: Port,
    pub sensor_maximum: Port,
    pub misfire_temperature_drop: Port,
    pub misfire_alarm_limit: Port,
    pub misfire_shutdown_limit: Port,
    pub compensation_interval: Port,
    pub compensation_gain: Port,
    pub compensation_max_step: Port,
    pub compensation_max_deviation: Port,
    pub compensation_limit: Port,
    pub temperature_fuel_sensitivity: Port,
    pub temperature_dead_band: Port,
    pub compensation_temperature_offset: Port,
    pub pressure_interval: Port,
    pub pressure_gain: Port,
    pub pressure_dead_band: Port,
    pub pressure_start_band: Port,
    pub pressure_compression_ratio: Port,
    pub pressure_peg_window: Port,
    pub pressure_fit_start: Port,
    pub pressure_fit_end: Port,
    pub pressure_timing_gain: Port,
    pub pressure_max_trim: Port,
    pub pressure_phasing_scale: Port,
    pub pressure_condition_limit: Port,
    pub pressure_tdc_correction: Port,
    pub pressure_gain_correction: Port,
    pub pressure_cut_cycles: Port,
    pub pressure_cut_spacing: Port,
    pub pressure_motored_window: Port,
    pub pressure_charge_pattern: Port,
}

/// Adds every parameter (all tunable) to the controller's interface.
pub fn add_parameters(b: &mut InterfaceBuilder) -> ParameterPorts {
    let mut add = |s: Signal| b.add(s, Causality::Parameter);
    ParameterPorts {
        fuel_start_speed: add(FUEL_START_SPEED),
        starter_release_speed: add(STARTER_RELEASE_SPEED),
        idle_speed: add(IDLE_SPEED),
        idle_hold_time: add(IDLE_HOLD_TIME),
        speed_ramp_rate: add(SPEED_RAMP_RATE),
        start_fuel: add(START_FUEL),
        governor_gain: add(GOVERNOR_GAIN),
        governor_integral_time: add(GOVERNOR_INTEGRAL_TIME),
        governor_derivative_time: add(GOVERNOR_DERIVATIVE_TIME),
        smoke_lambda: add(SMOKE_LAMBDA),
        volumetric_efficiency: add(VOLUMETRIC_EFFICIENCY),
        full_load_speed: add(FULL_LOAD_SPEED),
        full_load_fuel: add(FULL_LOAD_FUEL),
        map_fuel: add(MAP_FUEL),
        map_main_soi: add(MAP_MAIN_SOI),
        map_rail_pressure: add(MAP_RAIL_PRESSURE),
        pilot_fuel: add(PILOT_FUEL),
        pilot_advance: add(PILOT_ADVANCE),
        post_fuel: add(POST_FUEL),
        post_delay: add(POST_DELAY),
        injector_nominal_flow: add(INJECTOR_NOMINAL_FLOW),
        injector_dead_time: add(INJECTOR_DEAD_TIME),
        rail_gain: add(RAIL_GAIN),
        rail_integral_time: add(RAIL_INTEGRAL_TIME),
        speed_cv_band: add(SPEED_CV_BAND),
        speed_stage: add(SPEED_STAGE),
        work_cv_band: add(WORK_CV_BAND),
        thermocouple_plausibility_limit: add(THERMOCOUPLE_PLAUSIBILITY_LIMIT),
        work_per_fuel_ratio: add(WORK_PER_FUEL_RATIO),
        regulation_band: add(REGULATION_BAND),
        exhaust_valid_delay: add(EXHAUST_VALID_DELAY),
        sensor_minimum: add(SENSOR_MINIMUM),
        sensor_maximum: add(SENSOR_MAXIMUM),
        misfire_temperature_drop: add(MISFIRE_TEMPERATURE_DROP),
        misfire_alarm_limit: add(MISFIRE_ALARM_LIMIT),
        misfire_shutdown_limit: add(MISFIRE_SHUTDOWN_LIMIT),
        compensation_interval: add(COMPENSATION_INTERVAL),
        compensation_gain: add(COMPENSATION_GAIN),
        compensation_max_step: add(COMPENSATION_MAX_STEP),
        compensation_max_deviation: add(COMPENSATION_MAX_DEVIATION),
        compensation_limit: add(COMPENSATION_LIMIT),
        temperature_fuel_sensitivity: add(TEMPERATURE_FUEL_SENSITIVITY),
        temperature_dead_band: add(TEMPERATURE_DEAD_BAND),
        compensation_temperature_offset: add(COMPENSATION_TEMPERATURE_OFFSET),
        pressure_interval: add(PRESSURE_INTERVAL),
        pressure_gain: add(PRESSURE_GAIN),
        pressure_dead_band: add(PRESSURE_DEAD_BAND),
        pressure_start_band: add(PRESSURE_START_BAND),
        pressure_compression_ratio: add(PRESSURE_COMPRESSION_RATIO),
        pressure_peg_window: add(PRESSURE_PEG_WINDOW),
        pressure_fit_start: add(PRESSURE_FIT_START),
        pressure_fit_end: add(PRESSURE_FIT_END),
        pressure_timing_gain: add(PRESSURE_TIMING_GAIN),
        pressure_max_trim: add(PRESSURE_MAX_TRIM),
        pressure_phasing_scale: add(PRESSURE_PHASING_SCALE),
        pressure_condition_limit: add(PRESSURE_CONDITION_LIMIT),
        pressure_tdc_correction: add(PRESSURE_TDC_CORRECTION),
        pressure_gain_correction: add(PRESSURE_GAIN_CORRECTION),
        pressure_cut_cycles: add(PRESSURE_CUT_CYCLES),
        pressure_cut_spacing: add(PRESSURE_CUT_SPACING),
        pressure_motored_window: add(PRESSURE_MOTORED_WINDOW),
        pressure_charge_pattern: add(PRESSURE_CHARGE_PATTERN),
    }
}

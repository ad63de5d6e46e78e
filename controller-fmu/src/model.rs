//! The controller as the FMI runtime sees it: reads the engine's outputs, the operator inputs and
//! the parameters, runs the functions of the paper's Figure 12 and writes the engine commands.
//!
//! At every communication point the crank speed and angle are sampled for the governor's speed
//! and the crank speed's half orders (`speed_order`, `speed_cv`: every `compensation_interval`
//! of steady running). Once per `task_period`, as an engine-control
//! unit's base task: governor, base map and rail control (all strategies); with `strategy` 1
//! or 2 the exhaust-temperature analysis, sensor checks and misfire shielding; with 1 the
//! compensation on the exhaust temperatures fused with the speed stage, with 2 the
//! cylinder-pressure loop. Between tasks the
//! commands hold. The controller sees only the engine's outputs.

use fmi_export::{Logger, Model, ModelError, Outcome, Status};
use serde::{Deserialize, Serialize};
use signals::controller::{ports, ControllerPorts};
use signals::cylinders::CYLINDERS;
use signals::{Interface, Values};

use crate::balance_observer::BalanceObserver;
use crate::crank_orders::{CrankOrders, OrderMeans};
use crate::exhaust_analysis::{statistics, ExhaustStatistics, SensorCheck};
use crate::exhaust_pattern_table;
use crate::fuel_compensation::{temperature_error, CompensationSettings, FuelCompensation};
use crate::governor::{Governor, GovernorInputs, GovernorSettings, Phase};
use crate::injection_map::{map_point, pulse_spectrum, rail_setpoint, MapSettings};
use crate::misfire::MisfireDetection;
use crate::pressure_loop::{PressureLoop, PressureSettings};
use crate::rail_control::RailControl;
use crate::speed_stage::{observe, significance, speed_cv, work_from_speed, SpeedObservation, SIGNIFICANT};
use crate::synchronous_speed::{Learning, SynchronousSpeed};
use crate::table::{interpolate, interpolate_column};
use crate::tooth_spacing::ToothSpacing;
use crate::work_estimate::{fuse, outlier, TemperatureReading, WORK_EVIDENCE};

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ControllerModel {
    governor: Governor,
    rail: RailControl,
    /// the crank speed's half orders over the current analysis interval
    orders: CrankOrders,
    /// end of the current analysis interval (NaN: not running steady)
    orders_due: f64,
    /// the last interval's half orders
    latest_orders: Option<OrderMeans>,
    speed_cv: f64,
    /// the last interval's `speed_stage::significance`
    speed_significance: f64,
    /// thermocouples found implausible against the speed stage (latched, weighted down)
    implausible: [bool; CYLINDERS],
    /// strategy 1's open-loop pattern over its steps
    balance: BalanceObserver,
    /// the governor's speed: the tooth speed less its learned periodic part
    governor_speed: SynchronousSpeed,
    governed_speed: f64,
    /// the ring's spacing errors behind each tooth, from the governor's learned pattern, for
    /// the pressure samples' angles
    tooth_spacing: ToothSpacing,
    sensors: SensorCheck,
    misfire: MisfireDetection,
    exhaust_loop: FuelCompensation,
    pressure_loop: PressureLoop,
    /// time the engine began running under the governor (NaN while it is not)
    running_since: f64,
    /// speed non-uniformity has left its band once: compensation may run
    compensation_started: bool,
    /// time of the base task's last run
    last_task: f64,
}

/// Slack of the task's due test, s: communication points are start + n·h, so the time since
/// the last task can fall short of a whole number of steps by rounding.
const TASK_TIME_TOLERANCE: f64 = 1e-9;
/// Time constant of the governor's speed filter, s (15 teeth at rated).
const GOVERNOR_SPEED_FILTER: f64 = 0.005;
/// A thermocouple found implausible is weighted down: its reading carries an extra variance of
/// this many times the squared plausibility limit (a standard deviation of 10 limits, 200 K).
const IMPLAUSIBLE_VARIANCE: f64 = 100.0;

impl Default for ControllerModel {
    fn default() -> Self {
        ControllerModel {
            governor: Governor::default(),
            rail: RailControl::default(),
            orders: CrankOrders::default(),
            orders_due: f64::NAN,
            latest_orders: None,
            speed_cv: 0.0,
            speed_significance: 0.0,
            implausible: [false; CYLINDERS],
            balance: BalanceObserver::default(),
            governor_speed: SynchronousSpeed::default(),
            governed_speed: 0.0,
            tooth_spacing: ToothSpacing::default(),
            sensors: SensorCheck::default(),
            misfire: MisfireDetection::default(),
            exhaust_loop: FuelCompensation::default(),
            pressure_loop: PressureLoop::default(),
            running_since: f64::NAN,
            compensation_started: false,
            last_task: f64::NAN,
        }
    }
}

fn compensation_settings(v: &Values, p: &ControllerPorts, interval: f64, gain: f64) -> CompensationSettings {
    let q = &p.parameters;
    CompensationSettings {
        interval,
        gain,
        max_step: v.real(q.compensation_max_step),
        max_deviation: v.real(q.compensation_max_deviation),
        limit: v.integer(q.compensation_limit),
    }
}

/// Cylinder `k`'s exhaust temperature reading less the mean of the cylinders on a balanced engine
/// of the type at fuel demand `fuel`, K (the ECU calibration `exhaust_pattern_table`).
fn exhaust_pattern(k: usize, fuel: f64) -> f64 {
    interpolate_column(&exhaust_pattern_table::FUEL, &exhaust_pattern_table::PATTERN, k, fuel)
}

fn cylinder_names(flags: &[bool; CYLINDERS]) -> String {
    (0..CYLINDERS).filter(|&k| flags[k]).map(signals::cylinders::cylinder_name).collect::<Vec<_>>().join(", ")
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

/// The exhaust temperature's rise over the charge air per unit of relative fuel: what converts a
/// reading's deviation into relative fuel.
fn temperature_rise(stats: &ExhaustStatistics, v: &Values) -> f64 {
    let p = ports();
    (stats.mean - v.real(p.boost_temperature)).max(1.0) * v.real(p.parameters.temperature_fuel_sensitivity)
}

/// Tables must rise along their breakpoints for interpolation to mean anything.
fn check_tables(v: &Values, p: &ControllerPorts) -> Result<(), ModelError> {
    let q = &p.parameters;
    for (name, port) in [("map_fuel", q.map_fuel), ("full_load_speed", q.full_load_speed)] {
        if v.reals(port).windows(2).any(|w| w[1] < w[0]) {
            return Err(ModelError(format!("the breakpoints of {name} must not decrease")));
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
            // the tooth speed less what repeats each cycle (ring errors, firing ripple, torsional
            // half orders): no lag, no fuel modulated in step with the firing order
            speed: self.governed_speed,
            start_request: v.boolean(p.start_request),
            speed_setpoint: v.real(p.speed_setpoint),
            boost_pressure: v.real(p.boost_pressure),
            boost_temperature: v.real(p.boost_temperature),
        };
        let governed = self.governor.step(&governor_settings(v, p), &inputs);
        if self.governor.phase != phase_before && log.wants(Status::Ok, "logEvents") {
            log.info(
                "logEvents",
                &format!("t = {time:.4} s: governor {:?} -> {:?}", phase_before, self.governor.phase),
            );
        }

        self.tooth_spacing.update(&self.governor_speed);
        let ratio = self.uniformity(v, time, governed.fuel, log);
        let map = map_settings(v, p);
        let rail_pressure = v.real(p.rail_pressure);
        let boost = v.real(p.boost_pressure);
        let q = &p.parameters;
        let pump = match self.governor.phase {
            Phase::Stopped => 0.0,
            _ => self.rail.step(
                rail_setpoint(&map, governed.fuel),
                rail_pressure,
                v.real(q.rail_gain),
                v.real(q.rail_integral_time),
                step,
            ),
        };
        let mut soi = [[0.0; CYLINDERS]; 3];
        let mut duration = [[0.0; CYLINDERS]; 3];
        let point = map_point(&map, governed.fuel, rail_pressure, boost);
        // the pressure loop's start-of-injection trims shift all pulses of a cylinder
        let trim = if v.integer(p.strategy) == 2 { self.pressure_loop.trim } else { [0.0; CYLINDERS] };
        for k in 0..CYLINDERS {
            let spectrum = pulse_spectrum(&map, &point, governed.fuel * ratio[k]);
            for i in 0..3 {
                soi[i][k] = spectrum.soi[i] + trim[k];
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
        v.set_real(p.fuel_demand, governed.fuel);
        v.set_real(p.rail_pump_command, pump);
    }
}

impl ControllerModel {
    /// The half orders' sample, at every communication point (an ECU's crank interrupt, not its
    /// task).
    fn sample_speed(&mut self, v: &Values, time: f64) {
        let p = ports();
        let angle = v.real(p.crank_angle);
        // the ring's spacing behind the tooth taken out of its speed (learned by the governor's
        // synchronous speed; at 75 % load it halves the half orders' engine-to-engine spread)
        self.orders.sample(time, angle, self.tooth_spacing.tooth_speed(angle, v.real(p.crank_speed)));
    }

    /// Closes an analysis interval of the half orders every `interval` of steady running (the
    /// sums restart whenever the engine is not): returns whether one closed now.
    fn analysis_due(&mut self, time: f64, steady: bool, interval: f64) -> bool {
        if !steady {
            self.orders_due = f64::NAN;
            return false;
        }
        if self.orders_due.is_nan() {
            self.orders.restart();
            self.orders_due = time + interval;
            return false;
        }
        if time + 1e-12 < self.orders_due {
            return false;
        }
        self.orders_due = time + interval;
        self.latest_orders = self.orders.take();
        true
    }

    /// The speed stage's observation of the last interval (None off the calibration, or while a
    /// cylinder is shielded: its signature is not a small deviation's).
    fn speed_observation(&self, v: &Values, fuel: f64, shielded: &[bool; CYLINDERS]) -> Option<SpeedObservation> {
        if shielded.iter().any(|&s| s) {
            return None;
        }
        observe(self.latest_orders.as_ref()?, fuel, v.real(ports().engine_speed))
    }

    /// Speed stage, exhaust-temperature analysis, misfire handling and the strategy's
    /// compensation loop; returns each cylinder's fuel ratio and writes the status outputs.
    fn uniformity(&mut self, v: &mut Values, time: f64, fuel: f64, log: &Logger) -> [f64; CYLINDERS] {
        let p = ports();
        let q = &p.parameters;
        let strategy = v.integer(p.strategy);
        let running = matches!(self.governor.phase, Phase::Idle | Phase::Running);
        if !running {
            self.running_since = f64::NAN;
        } else if self.running_since.is_nan() {
            self.running_since = time;
        }
        let monitoring = strategy >= 1;
        let readings: [f64; CYLINDERS] = std::array::from_fn(|k| v.reals(p.exhaust_temperature_sensor)[k]);
        let valid = running && time - self.running_since >= v.real(q.exhaust_valid_delay);
        if monitoring && valid {
            let failed = self.sensors.check(&readings, v.real(q.sensor_minimum), v.real(q.sensor_maximum));
            if failed.iter().any(|&f| f) && log.wants(Status::Ok, "logEvents") {
                log.info(
                    "logEvents",
                    &format!(
                        "t = {time:.3} s: exhaust temperature sensor out of range, cylinder {}",
                        cylinder_names(&failed)
                    ),
                );
            }
            // a cylinder the pressure loop has just cut out reads cold for the loop's own reason
            let cut = |k: usize| strategy == 2 && self.pressure_loop.cut_recently(k, time);
            let candidates: [bool; CYLINDERS] =
                std::array::from_fn(|k| !self.sensors.failed[k] && !self.misfire.misfiring[k] && !cut(k));
            let (alarm, shutdown) = (self.misfire.alarm, self.misfire.shutdown);
            let misfires = self.misfire.detect(
                &readings,
                &candidates,
                v.real(q.misfire_temperature_drop),
                v.integer(q.misfire_alarm_limit),
                v.integer(q.misfire_shutdown_limit),
            );
            if log.wants(Status::Ok, "logEvents") {
                if misfires.iter().any(|&m| m) {
                    log.info(
                        "logEvents",
                        &format!("t = {time:.3} s: misfire, cylinder {} shielded", cylinder_names(&misfires)),
                    );
                }
                if self.misfire.alarm && !alarm {
                    log.info("logEvents", &format!("t = {time:.3} s: misfire alarm"));
                }
                if self.misfire.shutdown && !shutdown {
                    log.info("logEvents", &format!("t = {time:.3} s: misfire shutdown, all injection stopped"));
                }
            }
        }
        let shielded = if monitoring { self.misfire.misfiring } else { [false; CYLINDERS] };
        let active: [bool; CYLINDERS] = std::array::from_fn(|k| !shielded[k]);
        let steady = self.governor.phase == Phase::Running
            && (v.real(p.engine_speed) - self.governor.reference).abs()
                <= v.real(q.regulation_band) * self.governor.reference;
        let speed_stage = v.boolean(q.speed_stage);
        // under strategy 1 an interval with a burst of the governor's limit cycle in it measures
        // the governor: TDC engine 6 of the benchmark at 25 % load had bursts at 10–13 s, its
        // first interval read `speed_cv` 0.020 (0.004 after), and strategy 1 started on it and
        // ended at 0.28 % against 0.09 % open loop. The pressure loop's cut-outs read as bursts
        // and hold the bins relearning, which would keep its `speed_cv` from ever being measured.
        let quiet = strategy == 1 && self.governor_speed.quieting();
        let analysed = self.analysis_due(time, valid && steady && !quiet, v.real(q.compensation_interval));
        let observation = if analysed { self.speed_observation(v, fuel, &shielded) } else { None };
        if analysed {
            let seen = observation.as_ref().and_then(work_from_speed);
            self.speed_cv = seen.as_ref().map_or(0.0, speed_cv);
            self.speed_significance = observation.as_ref().and_then(significance).unwrap_or(0.0);
            v.set_real(p.speed_significance, self.speed_significance);
            let seen: [f64; CYLINDERS] = seen.map_or([0.0; CYLINDERS], |x| std::array::from_fn(|k| x[k]));
            v.reals_mut(p.speed_work_estimate).copy_from_slice(&seen);
            if let Some(orders) = &self.latest_orders {
                v.reals_mut(p.speed_order).copy_from_slice(&orders.mean);
                let errors = orders.variance.map(f64::sqrt);
                v.reals_mut(p.speed_order_error).copy_from_slice(&errors);
            }
        }
        // the speed index gates the start where the half orders stand out of a balanced engine's
        // noise: TDC offsets of σ 0.3° alone give `speed_cv` 0.003–0.007 at 25 % load (TDC engine 2
        // of the benchmark read 0.0044 and started, 0.08 % → 0.19 %); without the speed stage the
        // temperatures alone do
        let speed_beyond_band = self.speed_cv > v.real(q.speed_cv_band) && self.speed_significance > SIGNIFICANT;
        self.compensation_started |= monitoring && valid && (!speed_stage || speed_beyond_band);

        let ratio = match strategy {
            1 => {
                let s = compensation_settings(v, p, v.real(q.compensation_interval), v.real(q.compensation_gain));
                self.exhaust_loop.shield(&active, &s);
                // with the speed stage every steady interval is measured, also before the start:
                // open-loop readings are the observer's best; the fused estimate may start the
                // loop where the speed alone sees too little of the pattern
                let measuring = analysed && valid && steady && !self.exhaust_loop.frozen;
                if measuring && (self.compensation_started || (speed_stage && observation.is_some())) {
                    let excluded: [bool; CYLINDERS] = std::array::from_fn(|k| self.sensors.failed[k] || shielded[k]);
                    // referred to the balanced engine's own pattern along the banks
                    let referred: [f64; CYLINDERS] = std::array::from_fn(|k| readings[k] - exhaust_pattern(k, fuel));
                    let stats = statistics(&referred, &excluded);
                    let rise = temperature_rise(&stats, v);
                    let step = match observation.as_ref().filter(|_| speed_stage) {
                        Some(obs) => self.fused_error(obs, &stats, fuel, v, time, log),
                        None => {
                            let offset =
                                interpolate(v.reals(q.map_fuel), v.reals(q.compensation_temperature_offset), fuel);
                            temperature_error(
                                &stats.deviation,
                                &stats.used,
                                &self.exhaust_loop.ratio,
                                offset,
                                rise,
                                v.real(q.temperature_dead_band),
                            )
                        }
                    };
                    let (error, spread) = step;
                    let fused_cv = (error.iter().map(|e| e * e).sum::<f64>() / CYLINDERS as f64).sqrt();
                    self.compensation_started |=
                        speed_stage && observation.is_some() && fused_cv > v.real(q.work_cv_band);
                    // with the speed stage the counter judges by what the speed sees, which the
                    // temperatures cannot talk it out of
                    let spread = if speed_stage && observation.is_some() { self.speed_cv } else { spread };
                    // the open-loop intervals before the start are the counter's first best: an
                    // interval that starts the loop may itself be an outlier (thermocouple-bias
                    // engine 4 at rated load: speed_cv 0.0006, then 0.0056 over one interval,
                    // one step on it and 0.0011 after, taken as the best: 0.12 % → 0.45 %)
                    if speed_stage && observation.is_some() && !self.compensation_started {
                        self.exhaust_loop.measure_unstarted(spread);
                    }
                    if self.compensation_started
                        && self.exhaust_loop.step(&error, spread, &stats.used, &active, &s)
                        && log.wants(Status::Ok, "logEvents")
                    {
                        log.info(
                            "logEvents",
                            &format!("t = {time:.3} s: compensation counter ran out, back to the best fuel ratios"),
                        );
                    }
                }
                self.exhaust_loop.ratio
            }
            2 => {
                let s = PressureSettings::from_values(v, p);
                let report =
                    self.pressure_loop.update(time, valid && steady, self.governor_speed.quieting(), &active, fuel, &s);
                if let Some(r) = report.filter(|_| log.wants(Status::Ok, "logEvents")) {
                    log.info(
                        "logEvents",
                        &format!(
                            "t = {time:.3} s: pressure loop: CV of IMEP {:.3} %, CA50 SD {:.3} deg, {} fits, condition {:.1e}{}",
                            100.0 * r.cv,
                            r.ca50_spread.to_degrees(),
                            r.fitted,
                            r.condition,
                            if r.backed_off {
                                "; counter ran out, best ratios and trims held"
                            } else if r.within_start_band {
                                "; within the start band, nothing moved"
                            } else if r.trims_only {
                                "; CA50 beyond its band: trims only"
                            } else {
                                ""
                            }
                        ),
                    );
                }
                let (gain, tdc) = self.pressure_loop.calibration();
                v.reals_mut(p.pressure_gain_estimate).copy_from_slice(&gain);
                v.reals_mut(p.pressure_tdc_estimate).copy_from_slice(&tdc);
                v.reals_mut(p.pressure_imep_estimate).copy_from_slice(&self.pressure_loop.imep);
                self.pressure_loop.command_ratio()
            }
            _ => [1.0; CYLINDERS],
        };
        let shutdown = monitoring && self.misfire.shutdown;
        let ratio = if shutdown { [0.0; CYLINDERS] } else { ratio };
        let status: [i32; CYLINDERS] = std::array::from_fn(|k| {
            if !monitoring {
                0
            } else if self.misfire.misfiring[k] {
                2
            } else if self.sensors.failed[k] {
                1
            } else if strategy == 1 && self.implausible[k] {
                3
            } else {
                0
            }
        });
        v.reals_mut(p.fuel_ratio).copy_from_slice(&ratio);
        v.integers_mut(p.cylinder_status).copy_from_slice(&status);
        v.set_boolean(p.alarm, monitoring && self.misfire.alarm);
        v.set_boolean(p.shutdown, shutdown);
        v.set_real(p.speed_cv, self.speed_cv);
        ratio
    }
}

impl ControllerModel {
    /// Strategy 1's step with the speed stage: each cylinder's relative work excess from the
    /// speed fused with the temperatures, thermocouples that contradict it latched implausible
    /// and weighted down; returns the errors (dead band applied) and the fused pattern's RMS.
    fn fused_error(
        &mut self,
        obs: &SpeedObservation,
        stats: &ExhaustStatistics,
        fuel: f64,
        v: &mut Values,
        time: f64,
        log: &Logger,
    ) -> ([f64; CYLINDERS], f64) {
        let q = &ports().parameters;
        let rise = temperature_rise(stats, v);
        let ratio = &self.exhaust_loop.ratio;
        let n = stats.used.iter().filter(|&&u| u).count().max(1) as f64;
        let mean_ratio = (0..CYLINDERS).filter(|&k| stats.used[k]).map(|k| ratio[k]).sum::<f64>() / n;
        let offsets: [f64; CYLINDERS] = std::array::from_fn(|k| ratio[k] - mean_ratio);
        let relative: [f64; CYLINDERS] = std::array::from_fn(|k| stats.deviation[k] / rise);
        self.balance.follow(fuel);
        let means = self.balance.add(obs, &relative, &stats.used, &offsets, v.real(q.work_per_fuel_ratio));
        let eta = means.eta;
        let limit = v.real(q.thermocouple_plausibility_limit) / rise;
        let implausible_variance = IMPLAUSIBLE_VARIANCE * limit * limit;
        let mut reading = TemperatureReading {
            relative: means.temperature,
            used: means.used,
            extra_variance: self.implausible.map(|i| if i { implausible_variance } else { 0.0 }),
        };
        let Some(mut fused) = fuse(&means.speed, &reading) else {
            return ([0.0; CYLINDERS], f64::INFINITY);
        };
        let mut newly = [false; CYLINDERS];
        while let Some((k, alternative)) = outlier(&means.speed, &reading, &fused, limit, implausible_variance) {
            self.implausible[k] = true;
            newly[k] = true;
            reading.extra_variance[k] = implausible_variance;
            fused = alternative;
        }
        if newly.iter().any(|&n| n) && log.wants(Status::Ok, "logEvents") {
            log.info(
                "logEvents",
                &format!(
                    "t = {time:.3} s: exhaust temperature implausible against the speed stage, cylinder {}",
                    cylinder_names(&newly)
                ),
            );
        }
        // the pattern now: the open-loop one moved by the ratios in force
        let work: [f64; CYLINDERS] = std::array::from_fn(|k| fused.work[k] + eta * offsets[k]);
        v.reals_mut(ports().work_estimate).copy_from_slice(&work);
        let dead_band = v.real(q.temperature_dead_band) / rise;
        // where the measurements do not tell a work pattern from none, no ratio moves
        let shown = fused.evidence >= WORK_EVIDENCE;
        let error = std::array::from_fn(|k| {
            // in fuel: the ratio that undoes it
            let e = if stats.used[k] { work[k] / eta } else { 0.0 };
            if shown && e.abs() > dead_band {
                e
            } else {
                0.0
            }
        });
        let spread = (work.iter().map(|w| w * w).sum::<f64>() / CYLINDERS as f64).sqrt();
        (error, spread)
    }
}

impl Model for ControllerModel {
    fn interface() -> &'static Interface {
        signals::controller::interface()
    }

    fn instantiate(_values: &Values) -> Self {
        ControllerModel::default()
    }

    fn initialize(&mut self, values: &mut Values, start_time: f64, log: &Logger) -> Result<Outcome, ModelError> {
        check_tables(values, ports())?;
        *self = ControllerModel::default();
        self.sample_speed(values, start_time);
        // commands for the state at the start, so the engine's first step already gets them
        self.control(values, start_time, 0.0, log);
        self.last_task = start_time;
        Ok(Outcome::Ok)
    }

    fn do_step(&mut self, values: &mut Values, time: f64, step: f64, log: &Logger) -> Result<Outcome, ModelError> {
        check_tables(values, ports())?;
        let now = time + step;
        self.sample_speed(values, now);
        let p = ports();
        let learning = match values.integer(p.strategy) {
            2 if self.pressure_loop.intervening(now) => Learning::Hold,
            2 if self.pressure_loop.relearning(now) => Learning::Relearn,
            _ => Learning::Follow,
        };
        let speed = self.governor_speed.sample(now, values.real(p.crank_angle), values.real(p.crank_speed), learning);
        // a light low-pass: the tooth speed moves in steps at its edges, which a task at every
        // point would otherwise differentiate one by one
        self.governed_speed = if self.governed_speed > 0.0 {
            self.governed_speed + (speed - self.governed_speed) * (step / GOVERNOR_SPEED_FILTER).min(1.0)
        } else {
            speed
        };
        // the pressure traces at every point, as the speed: 0.9° apart at 1e-4 s and rated
        if values.integer(p.strategy) == 2 {
            self.pressure_loop.sample(
                self.tooth_spacing.corrected(values.real(p.crank_angle)),
                values.reals(p.cylinder_pressure),
                values.real(p.boost_pressure),
                values.real(p.parameters.pressure_peg_window),
            );
        }
        // the base task runs at the first point at or after a period since its last run, over
        // the time since then
        let since_last = now - self.last_task;
        if since_last >= values.real(ports().task_period) - TASK_TIME_TOLERANCE {
            self.control(values, now, since_last, log);
            self.last_task = now;
        }
        Ok(Outcome::Ok)
    }

    fn validate(&self) -> Result<(), String> {
        if self.governor_speed.is_consistent() && self.orders.is_consistent() && self.tooth_spacing.is_consistent() {
            Ok(())
        } else {
            Err("the restored controller state is malformed".into())
        }
    }
}

//! Cylinder-pressure loop (`strategy` = 2) as production pressure-based control does it: each
//! sensor is calibrated once the loop starts by cutting its cylinder out for
//! `pressure_cut_cycles` motored cycles (in turn, its fuel shared by the others): a polytrope
//! fitted about TDC to the motored cycles gives the piston's TDC against the ECU's angle and,
//! pegged against the boost pressure, the sensor's gain relative to the others
//! (`pressure_analysis`). From every interval's mean traces, corrected by them, each cylinder's
//! IMEP is balanced by fuel ratios (the bounded, centred steps of `fuel_compensation`) and its
//! CA50 (pressure ratio against the compression polytrope) by a trim of its start of injection.
//! The loop keeps the best ratios and trims by its own measure and returns to them when the
//! compensation counter runs out.
//!
//! Why cut-outs: on the firing cycle the fit must end before the pilot, and on that window the
//! TDC shift is nearly collinear with the amplitude (and the exponent), so the ring's tooth errors
//! in the sample angles (phase-locked at a 1 ms step) come out as TDC errors of 0.1–0.3°. With
//! `pressure_cut_cycles` 0 the loop falls back on that compression fit.

use serde::{Deserialize, Serialize};
use signals::controller::ControllerPorts;
use signals::cylinders::CYLINDERS;
use signals::Values;

use crate::charge_pattern_table;
use crate::exhaust_analysis::coefficient_of_variation;
use crate::fuel_compensation::{equalize, CompensationSettings};
use crate::pressure_analysis::{
    ca50, firing_angle, fit_polytrope, fit_polytrope_on, imep, AnalysisSettings, Point, Polytrope, TraceAccumulator,
};
use crate::table::interpolate_column;

const PI: f64 = std::f64::consts::PI;

/// Nominal geometry the controller assumes (its parameters).
#[derive(Debug, Clone, Copy)]
pub struct Geometry {
    pub bore: f64,
    pub stroke: f64,
    pub rod_ratio: f64,
}

impl Geometry {
    /// Displaced volume above BDC at crank angle `theta` from TDC (the clearance volume drops
    /// out of ∮ p dV), m³.
    pub fn swept_volume(&self, theta: f64) -> f64 {
        let radius = self.stroke / 2.0;
        let (sin, cos) = theta.sin_cos();
        let rod = radius / self.rod_ratio;
        let piston = radius * (1.0 - cos) + rod * (1.0 - (1.0 - self.rod_ratio * self.rod_ratio * sin * sin).sqrt());
        std::f64::consts::PI / 4.0 * self.bore * self.bore * piston
    }

    pub fn displacement(&self) -> f64 {
        std::f64::consts::PI / 4.0 * self.bore * self.bore * self.stroke
    }
}

/// A step counts as an improvement when the loop's measure fell by at least this fraction (as
/// for the fuel compensation's counter).
const IMPROVEMENT: f64 = 0.05;
/// The sensor calibration (gain, TDC) is the mean of up to this many intervals' estimates.
const CALIBRATION_MEMORY: u32 = 8;
/// Relative gains outside this band are taken for a failed fit, not a sensor.
const GAIN_BAND: f64 = 0.2;
/// A CV of the IMEP readings this many times the start band starts the loop in one interval.
const CLEAR_OF_BAND: f64 = 4.0;
/// Intervals for which bursts of the governor's limit cycle hold the loop's analysis: a burst
/// after the cut-outs lasted 8.6 s (TDC engine 6 of the benchmark at 25 % load).
const BURST_HOLD: f64 = 3.0;
/// Cut-outs tried per cylinder before its calibration is given up.
const CUT_TRIES: u32 = 3;
/// After a cut-out, the time the governor's speed still holds: the restored cylinder's first
/// cycles and the last injections commanded for the cut reach the shaft (two cycles at idle), s.
const CUT_SETTLING: f64 = 0.3;
/// After a cut-out, the time its cylinder's thermocouple takes to read its firing temperature
/// again (three of the 3 s time constants of a sheathed thermocouple), s.
const CUT_TEMPERATURE_RECOVERY: f64 = 10.0;

#[derive(Debug, Clone, Copy)]
pub struct PressureSettings {
    pub compensation: CompensationSettings,
    /// relative IMEP deviation below which a ratio is not moved
    pub dead_band: f64,
    /// CV of the IMEP readings at or below which the loop has not started, at quarter load and
    /// below (`start_band_at`)
    pub start_band: f64,
    /// the same from half load up
    pub start_band_half_load: f64,
    /// standard deviation of the CA50 readings at or below which the trims wait for the IMEP
    /// readings' start, rad (0: they always wait)
    pub phasing_band: f64,
    pub analysis: AnalysisSettings,
    /// half width about BDC of the pegging window, rad
    pub peg_window: f64,
    /// fraction of a CA50 deviation corrected per step
    pub timing_gain: f64,
    /// largest injection-timing trim, rad
    pub max_trim: f64,
    /// CA50 standard deviation worth 1 % CV of IMEP in the loop's measure, rad
    pub phasing_scale: f64,
    /// fits with a worse conditioned normal matrix are not used
    pub condition_limit: f64,
    /// share of the fitted TDC differences and of the relative gains the loop uses
    pub tdc_correction: f64,
    pub gain_correction: f64,
    /// motored cycles per cut-out (0: no cut-out calibration)
    pub cut_cycles: u32,
    /// time between cut-outs, s
    pub cut_spacing: f64,
    /// half width of the motored fit's window about TDC, rad
    pub motored_window: f64,
    /// refer the relative gains to the engine type's trapped-pressure pattern
    pub charge_pattern: bool,
}

impl PressureSettings {
    pub fn from_values(v: &Values, p: &ControllerPorts) -> PressureSettings {
        let q = &p.parameters;
        PressureSettings {
            compensation: CompensationSettings {
                interval: v.real(q.pressure_interval),
                gain: v.real(q.pressure_gain),
                max_step: v.real(q.compensation_max_step),
                max_deviation: v.real(q.compensation_max_deviation),
                limit: v.integer(q.compensation_limit),
            },
            dead_band: v.real(q.pressure_dead_band),
            start_band: v.real(q.pressure_start_band),
            start_band_half_load: v.real(p.pressure_start_band_half_load),
            phasing_band: v.real(p.pressure_phasing_band),
            analysis: AnalysisSettings {
                geometry: Geometry {
                    bore: v.real(p.bore),
                    stroke: v.real(p.stroke),
                    rod_ratio: v.real(p.connecting_rod_ratio),
                },
                compression_ratio: v.real(q.pressure_compression_ratio),
                fit_start: -v.real(q.pressure_fit_start),
                fit_end: -v.real(q.pressure_fit_end),
            },
            peg_window: v.real(q.pressure_peg_window),
            timing_gain: v.real(q.pressure_timing_gain),
            max_trim: v.real(q.pressure_max_trim),
            phasing_scale: v.real(q.pressure_phasing_scale),
            condition_limit: v.real(q.pressure_condition_limit),
            tdc_correction: v.real(q.pressure_tdc_correction),
            gain_correction: v.real(q.pressure_gain_correction),
            cut_cycles: v.integer(q.pressure_cut_cycles).max(0) as u32,
            cut_spacing: v.real(q.pressure_cut_spacing),
            motored_window: v.real(q.pressure_motored_window),
            charge_pattern: v.boolean(q.pressure_charge_pattern),
        }
    }

    /// The start band at the governor's fuel demand `fuel` (kg per cylinder and cycle): the
    /// readings' errors on uniform engines are largest against the type's own spread at low
    /// load (tuning seed 11: 0.09-0.13 % against 0.09 % at 25 % load, 0.05-0.10 % against
    /// 0.12-0.13 % at 75-100 %), so the band is wider there. Linear between the type's
    /// quarter- and half-load demands (the charge calibration's first two loads).
    pub fn start_band_at(&self, fuel: f64) -> f64 {
        let (quarter, half) = (charge_pattern_table::FUEL[0], charge_pattern_table::FUEL[1]);
        let share = ((fuel - quarter) / (half - quarter)).clamp(0.0, 1.0);
        self.start_band + share * (self.start_band_half_load - self.start_band)
    }
}

/// What one step of the loop saw, for the log.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PressureReport {
    /// CV of the corrected IMEP estimates
    pub cv: f64,
    /// standard deviation of the CA50 estimates, rad
    pub ca50_spread: f64,
    /// cylinders with a usable compression fit
    pub fitted: usize,
    /// worst condition number of the fits the calibration used (scaled normal equations)
    pub condition: f64,
    /// the counter ran out: the best ratios and trims are back and held
    pub backed_off: bool,
    /// the readings were within the start band: nothing moved
    pub within_start_band: bool,
    /// the IMEP readings were within the start band, the CA50 readings beyond theirs: the trims
    /// moved, the fuel ratios not
    pub trims_only: bool,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PressureLoop {
    trace: TraceAccumulator,
    collecting: bool,
    /// fuel ratios on the base quantity
    pub ratio: [f64; CYLINDERS],
    /// start-of-injection trims, rad (positive: earlier), added to every pulse
    pub trim: [f64; CYLINDERS],
    /// each sensor's gain relative to the mean of the sensors
    pub gain: [f64; CYLINDERS],
    /// each cylinder's fitted TDC on the nominal angle (common bias included), rad
    pub shift: [f64; CYLINDERS],
    /// each cylinder's IMEP as the last step read it (0: not read), Pa
    pub imep: [f64; CYLINDERS],
    calibrated: [u32; CYLINDERS],
    next_step: f64,
    best_measure: f64,
    best_ratio: [f64; CYLINDERS],
    best_trim: [f64; CYLINDERS],
    reference: f64,
    without_improvement: i32,
    /// the counter ran out: the best state is held
    pub frozen: bool,
    /// the readings left the start band (`step`): the loop steps from then on
    started: bool,
    /// the CV of the IMEP readings of the interval before, while not started
    previous_cv: f64,
    /// the CA50 readings left their band (`step`): the trims step from then on
    phasing_started: bool,
    /// the standard deviation of the CA50 readings of the interval before, rad
    previous_ca50_spread: f64,
    /// since when bursts of the governor's limit cycle hold the analysis (NaN: not held since the
    /// last analysed interval)
    held_since: f64,
    /// cut-out calibration: the cylinder cut now, its BDC crossings since, its motored trace
    cut: Option<usize>,
    cut_cycles: u32,
    cut_crossings: u32,
    cut_angle: f64,
    next_cut: f64,
    motored: TraceAccumulator,
    /// each cylinder's fit of its motored cycles
    pub motored_fit: [Option<Polytrope>; CYLINDERS],
    motored_boost: [f64; CYLINDERS],
    /// the governor's fuel demand at each cylinder's cut-out, kg (keys the charge pattern)
    motored_fuel: [f64; CYLINDERS],
    cut_tries: [u32; CYLINDERS],
    /// when each cylinder's last cut-out ended, s
    cut_end: [f64; CYLINDERS],
    /// after each step and each cut-out the governor's synchronous speed relearns its pattern
    /// without passing it on until this time, s, one interval later (`SynchronousSpeed::sample`):
    /// while the loop steps the governor works on the cycle mean (a load step's dip is the same,
    /// 1447.5 r/min from 50 to 100 % load on the flow-spread-only engine)
    relearn_until: f64,
}

impl Default for PressureLoop {
    fn default() -> Self {
        PressureLoop {
            trace: TraceAccumulator::default(),
            collecting: false,
            ratio: [1.0; CYLINDERS],
            trim: [0.0; CYLINDERS],
            gain: [1.0; CYLINDERS],
            shift: [0.0; CYLINDERS],
            imep: [0.0; CYLINDERS],
            calibrated: [0; CYLINDERS],
            next_step: f64::NAN,
            best_measure: f64::INFINITY,
            best_ratio: [1.0; CYLINDERS],
            best_trim: [0.0; CYLINDERS],
            reference: f64::INFINITY,
            without_improvement: 0,
            frozen: false,
            started: false,
            previous_cv: 0.0,
            phasing_started: false,
            previous_ca50_spread: 0.0,
            held_since: f64::NAN,
            cut: None,
            cut_cycles: 0,
            cut_crossings: 0,
            cut_angle: f64::NAN,
            next_cut: f64::NAN,
            motored: TraceAccumulator::default(),
            motored_fit: [None; CYLINDERS],
            motored_boost: [0.0; CYLINDERS],
            motored_fuel: [0.0; CYLINDERS],
            cut_tries: [0; CYLINDERS],
            cut_end: [f64::NEG_INFINITY; CYLINDERS],
            relearn_until: f64::NEG_INFINITY,
        }
    }
}

/// Cylinder `k`'s trapped pressure relative to the mean of the cylinders on a balanced engine of
/// the type at fuel demand `fuel` (the ECU calibration `charge_pattern_table`).
fn charge_pattern(k: usize, fuel: f64) -> f64 {
    interpolate_column(&charge_pattern_table::FUEL, &charge_pattern_table::PATTERN, k, fuel)
}

fn median(mut values: Vec<f64>) -> Option<f64> {
    values.sort_by(f64::total_cmp);
    let n = values.len();
    (n > 0).then(|| if n % 2 == 1 { values[n / 2] } else { 0.5 * (values[n / 2 - 1] + values[n / 2]) })
}

fn mean_of(values: &[f64; CYLINDERS], used: &[bool; CYLINDERS]) -> Option<f64> {
    let n = used.iter().filter(|&&u| u).count();
    (n > 0).then(|| (0..CYLINDERS).filter(|&k| used[k]).map(|k| values[k]).sum::<f64>() / n as f64)
}

impl PressureLoop {
    /// One sample of every cylinder's pressure (at each communication point: the finer the
    /// better for the fit and the integrals).
    pub fn sample(&mut self, crank_angle: f64, pressures: &[f64], boost: f64, peg_window: f64) {
        if self.collecting {
            self.trace.sample(crank_angle, pressures, boost, peg_window);
        }
        if let Some(k) = self.cut {
            // cycles from BDC before compression: the first after the cut has no injection
            let phi = firing_angle(crank_angle, k);
            if self.cut_angle < -PI && phi >= -PI && phi - self.cut_angle < PI {
                self.cut_crossings += 1;
            }
            self.cut_angle = phi;
            if self.cut_crossings >= 1 && self.cut_crossings <= self.cut_cycles {
                if let Some(&p) = pressures.get(k) {
                    self.motored.sample_one(k, crank_angle, p, boost, peg_window);
                }
            }
        }
    }

    /// The fuel ratios to command: `ratio`, with the cylinder being cut out at 0 and its fuel
    /// shared by the others, so that the governor sees no change of torque.
    pub fn command_ratio(&self) -> [f64; CYLINDERS] {
        let mut ratio = self.ratio;
        if let Some(k) = self.cut {
            let total: f64 = ratio.iter().sum();
            let rest = total - ratio[k];
            ratio[k] = 0.0;
            if rest > 0.0 {
                ratio = ratio.map(|r| r * total / rest);
            }
        }
        ratio
    }

    /// Whether a cut-out is under way or ended less than `CUT_SETTLING` ago (the governor's
    /// speed then holds its learned pattern: `SynchronousSpeed::sample`).
    pub fn intervening(&self, time: f64) -> bool {
        self.cut.is_some() || time < self.last_cut_end() + CUT_SETTLING
    }

    /// Whether the loop stepped less than an interval ago.
    pub fn relearning(&self, time: f64) -> bool {
        time < self.relearn_until
    }

    /// When the last cut-out of any cylinder ended, s (−∞ before the first).
    fn last_cut_end(&self) -> f64 {
        self.cut_end.iter().copied().fold(f64::NEG_INFINITY, f64::max)
    }

    /// Whether cylinder `k` is cut out now or was less than `CUT_TEMPERATURE_RECOVERY` ago: its
    /// exhaust temperature reads low for the loop's own reason, which the misfire detection
    /// must not take for a misfire.
    pub fn cut_recently(&self, k: usize, time: f64) -> bool {
        self.cut == Some(k) || self.cut_end.get(k).is_some_and(|&end| time < end + CUT_TEMPERATURE_RECOVERY)
    }

    /// The calibration as it stands: each sensor's relative gain and each cylinder's TDC about
    /// the mean of the calibrated cylinders (the loop's diagnostics).
    pub fn calibration(&self) -> ([f64; CYLINDERS], [f64; CYLINDERS]) {
        let calibrated: [bool; CYLINDERS] = std::array::from_fn(|k| self.calibrated[k] > 0);
        let common = mean_of(&self.shift, &calibrated).unwrap_or(0.0);
        (self.gain, std::array::from_fn(|k| if calibrated[k] { self.shift[k] - common } else { 0.0 }))
    }

    /// Whether every active cylinder has had its cut-out (a fit, or three tries).
    fn cut_out_done(&self, active: &[bool; CYLINDERS]) -> bool {
        (0..CYLINDERS).all(|k| !active[k] || self.motored_fit[k].is_some() || self.cut_tries[k] >= CUT_TRIES)
    }

    /// The cut-out calibration, one cylinder at a time: `cut_cycles` motored cycles each, fitted
    /// about TDC for its TDC and its sensor's gain (relative to the mean of the sensors).
    fn cut_out(&mut self, time: f64, active: &[bool; CYLINDERS], fuel: f64, s: &PressureSettings) {
        match self.cut {
            Some(k) if self.cut_crossings > self.cut_cycles => {
                let trace = self.motored.trace(k);
                let window = (-s.motored_window, s.motored_window);
                self.motored_fit[k] = self
                    .motored
                    .peg(k)
                    .and_then(|(base, _)| fit_polytrope_on(&trace, base, None, None, window, &s.analysis))
                    .filter(|f| f.condition <= s.condition_limit);
                self.motored_boost[k] = self.motored.peg(k).map_or(0.0, |(_, boost)| boost);
                self.motored_fuel[k] = fuel;
                self.cut_tries[k] += 1;
                self.cut = None;
                self.cut_end[k] = time;
                // between the cut-outs and for an interval after the last, the governor works on
                // the cycle mean while its bins learn the restored pattern (followed tooth by
                // tooth, the half-learned pattern set off bursts of the cycle-frequency limit
                // cycle: fuel from 0 to 1.6 times its mean, 4 s after the last cut-out on TDC
                // engine 1 at 25 % load, which the loop's first interval read as 9 % CV of IMEP)
                self.relearn_until = time + s.compensation.interval;
                self.next_cut = time + s.cut_spacing;
                if self.cut_out_done(active) {
                    self.calibrate_from_cut_outs(active, s);
                }
            }
            Some(_) => {}
            None if self.next_cut.is_nan() => self.next_cut = time + s.cut_spacing,
            None if time + 1e-12 >= self.next_cut => {
                let next = (0..CYLINDERS)
                    .find(|&k| active[k] && self.motored_fit[k].is_none() && self.cut_tries[k] < CUT_TRIES);
                if let Some(k) = next {
                    self.cut = Some(k);
                    self.cut_cycles = s.cut_cycles;
                    self.cut_crossings = 0;
                    self.cut_angle = f64::NAN;
                }
            }
            None => {}
        }
    }

    fn calibrate_from_cut_outs(&mut self, active: &[bool; CYLINDERS], s: &PressureSettings) {
        let tdc = 0.0;
        // per unit of the boost pressure at its cut-out: the cut-outs follow one another over
        // half a minute, in which the boost may still drift
        let rises: [f64; CYLINDERS] = std::array::from_fn(|k| {
            let boost = self.motored_boost[k];
            // with ideal sensors a cylinder's rise is the engine type's trapped pressure there
            let charge = if s.charge_pattern { charge_pattern(k, self.motored_fuel[k]) } else { 1.0 };
            match self.motored_fit[k] {
                Some(f) if active[k] && boost > 0.0 => f.rise_to(&s.analysis, tdc) / boost / charge,
                _ => 0.0,
            }
        });
        let used: [bool; CYLINDERS] = std::array::from_fn(|k| rises[k] > 0.0);
        let Some(mean) = mean_of(&rises, &used).filter(|_| used.iter().filter(|&&u| u).count() >= 2) else {
            return;
        };
        for k in (0..CYLINDERS).filter(|&k| used[k]) {
            let gain = rises[k] / mean;
            if let (Some(fit), true) = (self.motored_fit[k], (gain - 1.0).abs() < GAIN_BAND) {
                self.gain[k] = gain;
                self.shift[k] = fit.shift;
                self.calibrated[k] = CALIBRATION_MEMORY;
            }
        }
    }

    /// The base task's part: shields inactive cylinders and, every interval while `running`,
    /// analyses the traces and steps ratios and trims. Returns a report when it stepped.
    /// `fuel`: the governor's fuel demand per cylinder and cycle, kg; `bursting`: the governor's
    /// speed has just seen a cycle of its limit cycle (`SynchronousSpeed::quieting`).
    pub fn update(
        &mut self,
        time: f64,
        running: bool,
        bursting: bool,
        active: &[bool; CYLINDERS],
        fuel: f64,
        s: &PressureSettings,
    ) -> Option<PressureReport> {
        if (0..CYLINDERS).any(|k| !active[k] && (self.ratio[k] != 0.0 || self.trim[k] != 0.0)) {
            equalize(&mut self.ratio, &[0.0; CYLINDERS], &[true; CYLINDERS], active, &s.compensation);
            self.centre_trims(active, s.max_trim);
        }
        if !running || self.frozen {
            self.next_step = f64::NAN;
            if let Some(k) = self.cut.take() {
                self.cut_end[k] = time;
            }
            self.next_cut = f64::NAN;
            if self.collecting {
                self.trace.clear();
                self.collecting = false;
            }
            return None;
        }
        if s.cut_cycles > 0 && !self.cut_out_done(active) {
            self.cut_out(time, active, fuel, s);
            self.next_step = f64::NAN;
            if self.collecting {
                self.trace.clear();
                self.collecting = false;
            }
            return None;
        }
        if bursting && self.held_since.is_nan() {
            self.held_since = time;
        }
        if bursting && time < self.held_since + BURST_HOLD * s.compensation.interval {
            // an interval with a burst of the governor's limit cycle in it reads the fuel the
            // governor modulates within the cycle as the cylinders' spread: TDC engine 6 of the
            // benchmark at 25 % load read 0.49 and 1.52 % in the first intervals after the
            // cut-outs (0.72 and 0.95 % true over them; 0.09 % open loop at the end), started on
            // them and ended at 0.15 %. The interval begins afresh, for a while: where the
            // governor's speed reads bursts throughout (coking engine 2 at rated load), held for
            // good the loop never stepped (2.94 % against 0.12 % with it)
            self.next_step = f64::NAN;
            self.trace.clear();
            self.collecting = false;
            return None;
        }
        if self.next_step.is_nan() {
            // the first interval after the cut-outs waits one interval: the last restored
            // cylinder and the governor settle (an interval begun at once read 1.1 % CV of IMEP
            // and 0.85° of CA50 spread on a uniform engine at 25 % load, which the loop's first
            // steps then followed)
            if time < self.last_cut_end() + s.compensation.interval {
                return None;
            }
            self.next_step = time + s.compensation.interval;
            self.trace.clear();
            self.collecting = true;
            return None;
        }
        if time + 1e-12 < self.next_step {
            return None;
        }
        self.next_step = time + s.compensation.interval;
        self.held_since = f64::NAN;
        let report = self.step(active, s.start_band_at(fuel), s);
        if report.is_some_and(|r| !r.within_start_band) {
            self.relearn_until = self.next_step;
        }
        self.trace.clear();
        report
    }

    fn centre_trims(&mut self, active: &[bool; CYLINDERS], max_trim: f64) {
        let mean = mean_of(&self.trim, active).unwrap_or(0.0);
        for (trim, &on) in self.trim.iter_mut().zip(active) {
            *trim = if on { (*trim - mean).clamp(-max_trim, max_trim) } else { 0.0 };
        }
    }

    /// Each cylinder's compression fit and the gains relative to the mean of the sensors the
    /// fits give.
    fn fits(
        &self,
        traces: &[Vec<Point>],
        active: &[bool; CYLINDERS],
        s: &PressureSettings,
    ) -> ([Option<Polytrope>; CYLINDERS], [Option<f64>; CYLINDERS]) {
        // the exponent is the cylinders' median, then held for each: heat loss differs little
        // between cylinders, while n and δ trade against each other on the window
        let free: Vec<f64> = (0..CYLINDERS)
            .filter(|&k| active[k])
            .filter_map(|k| fit_polytrope(&traces[k], self.trace.peg(k)?.0, None, &s.analysis))
            .map(|f| f.exponent)
            .collect();
        let exponent = median(free);
        let fits: [Option<Polytrope>; CYLINDERS] = std::array::from_fn(|k| {
            let (p, _) = self.trace.peg(k)?;
            if !active[k] {
                return None;
            }
            fit_polytrope(&traces[k], p, Some(exponent?), &s.analysis).filter(|f| f.condition <= s.condition_limit)
        });
        let rises: [f64; CYLINDERS] = std::array::from_fn(|k| fits[k].map_or(0.0, |f| f.rise(&s.analysis)));
        let used: [bool; CYLINDERS] = std::array::from_fn(|k| fits[k].is_some() && rises[k] > 0.0);
        let mean = if used.iter().filter(|&&u| u).count() >= 2 { mean_of(&rises, &used) } else { None };
        let gains = std::array::from_fn(|k| {
            let g = rises[k] / mean?;
            (used[k] && (g - 1.0).abs() < GAIN_BAND).then_some(g)
        });
        (fits, gains)
    }

    /// `start_band`: the start band at this fuel demand.
    fn step(&mut self, active: &[bool; CYLINDERS], start_band: f64, s: &PressureSettings) -> Option<PressureReport> {
        let g = &s.analysis.geometry;
        let traces: Vec<Vec<Point>> = (0..CYLINDERS).map(|k| self.trace.trace(k)).collect();
        let from_cut_outs = s.cut_cycles > 0;
        let (fits, gains) = if from_cut_outs {
            // calibrated on the motored cycles: this interval's compression stroke gives only
            // the amplitude of the motored curve for the pressure ratio
            let fits = std::array::from_fn(|k| {
                let motored = self.motored_fit[k].filter(|_| active[k])?;
                let (base, _) = self.trace.peg(k)?;
                let window = (s.analysis.fit_start, s.analysis.fit_end);
                fit_polytrope_on(&traces[k], base, Some(motored.exponent), Some(motored.shift), window, &s.analysis)
            });
            (fits, [None; CYLINDERS])
        } else {
            self.fits(&traces, active, s)
        };
        for k in 0..CYLINDERS {
            if let (Some(fit), Some(gain)) = (fits[k], gains[k]) {
                let n = (self.calibrated[k] + 1).min(CALIBRATION_MEMORY);
                self.calibrated[k] = n;
                self.gain[k] += (gain - self.gain[k]) / n as f64;
                self.shift[k] += (fit.shift - self.shift[k]) / n as f64;
            }
        }
        let calibrated: [bool; CYLINDERS] = std::array::from_fn(|k| active[k] && self.calibrated[k] > 0);
        // only the differences between the cylinders' TDCs are known
        let common = mean_of(&self.shift, &calibrated).unwrap_or(0.0);
        // the ring's tooth errors sit in the sample angles, so the fitted differences carry
        // errors of their own: the loop uses a share of them (`pressure_tdc_correction`)
        let shift: [f64; CYLINDERS] =
            std::array::from_fn(|k| if calibrated[k] { s.tdc_correction * (self.shift[k] - common) } else { 0.0 });
        let gain: [f64; CYLINDERS] = std::array::from_fn(|k| 1.0 + s.gain_correction * (self.gain[k] - 1.0));
        // integrals and crossings over sample positions, each cycle weighted alike
        let positions: Vec<Vec<Point>> = (0..CYLINDERS).map(|k| self.trace.by_position(k)).collect();
        let imeps: [Option<f64>; CYLINDERS] =
            std::array::from_fn(
                |k| if active[k] { imep(&positions[k], shift[k], g).map(|w| w / gain[k]) } else { None },
            );
        let phasing: [Option<f64>; CYLINDERS] = std::array::from_fn(|k| {
            let fit = fits[k]?;
            // pegged: the reading at BDC is (1 + g)·boost + o
            let (p, boost) = self.trace.peg(k)?;
            let offset = p - gain[k] * boost;
            calibrated[k].then(|| ca50(&positions[k], &fit, offset, shift[k], &s.analysis)).flatten()
        });
        let counted: [bool; CYLINDERS] = std::array::from_fn(|k| imeps[k].is_some());
        if counted.iter().filter(|&&c| c).count() < 2 {
            return None;
        }
        let values: [f64; CYLINDERS] = std::array::from_fn(|k| imeps[k].unwrap_or(0.0));
        self.imep = values;
        let cv = coefficient_of_variation(&values, &counted);
        let timed: [bool; CYLINDERS] = std::array::from_fn(|k| phasing[k].is_some());
        let angles: [f64; CYLINDERS] = std::array::from_fn(|k| phasing[k].unwrap_or(0.0));
        let n_timed = timed.iter().filter(|&&t| t).count();
        let mean_ca50 = mean_of(&angles, &timed).unwrap_or(0.0);
        let ca50_spread = if n_timed >= 2 {
            ((0..CYLINDERS).filter(|&k| timed[k]).map(|k| (angles[k] - mean_ca50).powi(2)).sum::<f64>()
                / n_timed as f64)
                .sqrt()
        } else {
            0.0
        };
        // the conditioning of the fits the calibration came from
        let condition = if from_cut_outs {
            self.motored_fit.iter().flatten().map(|f| f.condition).fold(0.0, f64::max)
        } else {
            fits.iter().flatten().map(|f| f.condition).fold(0.0, f64::max)
        };
        let fitted = fits.iter().flatten().count();
        let mut report = PressureReport {
            cv,
            ca50_spread,
            fitted,
            condition,
            backed_off: false,
            within_start_band: false,
            trims_only: false,
        };
        // a uniform engine reads its own calibration's errors: steps on them would make it worse.
        // Near the band, two intervals in a row: the first after the cut-outs can still carry
        // the last restored cylinder's settling (0.73 % against 0.30 % true on thermocouple
        // engine 2 at 75 % load); far above it (flow errors read 2-4 %) one is enough
        self.started |= start_band <= 0.0 || cv > CLEAR_OF_BAND * start_band || cv.min(self.previous_cv) > start_band;
        self.previous_cv = cv;
        // the CA50 readings tell a phasing spread apart where the IMEP readings cannot: on the
        // tuning seed's uniform engines they read 0.04-0.14° (their type's spread, rising with
        // load), on its TDC engines (σ 0.3°) 0.23-0.44°, steady from interval to interval, while
        // their IMEP readings overlap (0.11-0.28 % and 0.13-0.38 %; the TDC engines' true spread,
        // 0.2 % at rated, is the phasing's)
        self.phasing_started |= s.phasing_band > 0.0 && ca50_spread.min(self.previous_ca50_spread) > s.phasing_band;
        self.previous_ca50_spread = ca50_spread;
        if !self.started && !self.phasing_started {
            report.within_start_band = true;
            return Some(report);
        }
        report.trims_only = !self.started;

        // the measure judges the ratios and trims in force over the interval just analysed
        let measure = cv + 0.01 * ca50_spread / s.phasing_scale.max(1e-12);
        if measure < self.best_measure * (1.0 - 1e-9) {
            self.best_measure = measure;
            self.best_ratio = self.ratio;
            self.best_trim = self.trim;
        }
        if measure < self.reference * (1.0 - IMPROVEMENT) {
            self.reference = measure;
            self.without_improvement = 0;
        } else {
            self.without_improvement += 1;
            if self.without_improvement > s.compensation.limit {
                self.frozen = true;
                self.ratio = self.best_ratio;
                self.trim = self.best_trim;
                self.centre_trims(active, s.max_trim);
                equalize(&mut self.ratio, &[0.0; CYLINDERS], &[true; CYLINDERS], active, &s.compensation);
                report.backed_off = true;
                return Some(report);
            }
        }
        if self.started {
            let mean = mean_of(&values, &counted).unwrap_or(0.0);
            let error: [f64; CYLINDERS] = std::array::from_fn(|k| {
                let relative = if counted[k] && mean.abs() > 1.0 { (values[k] - mean) / mean } else { 0.0 };
                if relative.abs() > s.dead_band {
                    relative
                } else {
                    0.0
                }
            });
            equalize(&mut self.ratio, &error, &counted, active, &s.compensation);
        }
        if s.timing_gain > 0.0 && n_timed >= 2 {
            // a late CA50 gets an earlier start
            for k in (0..CYLINDERS).filter(|&k| timed[k] && active[k]) {
                self.trim[k] += s.timing_gain * (angles[k] - mean_ca50);
            }
            self.centre_trims(active, s.max_trim);
        }
        Some(report)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CYCLE: f64 = 4.0 * PI;

    use crate::pressure_analysis::firing_angle;
    use crate::pressure_analysis::tests::{Cycle, DEG, SETTINGS};

    fn settings() -> PressureSettings {
        PressureSettings {
            compensation: CompensationSettings {
                interval: 0.32,
                gain: 0.5,
                max_step: 0.03,
                max_deviation: 0.15,
                limit: 3,
            },
            dead_band: 2e-4,
            start_band: 0.0,
            start_band_half_load: 0.0,
            phasing_band: 0.0,
            analysis: SETTINGS,
            peg_window: 10.0 * DEG,
            timing_gain: 0.5,
            max_trim: 2.0 * DEG,
            phasing_scale: DEG,
            condition_limit: 1e8,
            tdc_correction: 1.0,
            gain_correction: 1.0,
            cut_cycles: 0,
            cut_spacing: 0.1,
            motored_window: 100.0 * DEG,
            charge_pattern: false,
        }
    }

    /// The `i`th 9° sample (1 ms at 1500 r/min) of the same cycle in every cylinder, read through
    /// `gain` and with the pistons `shift` late.
    fn sample(
        l: &mut PressureLoop,
        cycle: &Cycle,
        gain: &[f64; CYLINDERS],
        shift: &[f64; CYLINDERS],
        i: usize,
        s: &PressureSettings,
    ) {
        let crank = (0.41 * DEG + i as f64 * 9.0 * DEG).rem_euclid(CYCLE);
        let p: [f64; CYLINDERS] =
            std::array::from_fn(|k| (1.0 + gain[k]) * cycle.at(firing_angle(crank, k) - shift[k]) + 0.1e5 * k as f64);
        l.sample(crank, &p, 4.5e5, s.peg_window);
    }

    /// An interval with a burst of the governor's limit cycle in it is not analysed: the next
    /// begins once the burst is over (here at 0.3 s, so the first report comes at 0.62 s, not
    /// at 0.32 s). Bursts without end hold it for `BURST_HOLD` intervals only (to 0.96 s).
    #[test]
    fn a_burst_of_the_governor_starts_the_interval_afresh() {
        let cycle = Cycle::new(4.5e5, 6.0e3, -8.0 * DEG, 45.0 * DEG);
        let s = settings();
        let reports = |bursting: &dyn Fn(f64) -> bool| {
            let mut l = PressureLoop::default();
            let mut reported = Vec::new();
            for i in 0..1400 {
                let time = i as f64 * 1e-3;
                sample(&mut l, &cycle, &[0.0; CYLINDERS], &[0.0; CYLINDERS], i, &s);
                if l.update(time, true, bursting(time), &[true; CYLINDERS], 5e-4, &s).is_some() {
                    reported.push(time);
                }
            }
            reported
        };
        let once = reports(&|t| (0.2..0.3).contains(&t));
        assert!(once.len() == 3 && (once[0] - 0.62).abs() < 1.5e-3, "{once:?}");
        let always = reports(&|_| true);
        let held = BURST_HOLD * s.compensation.interval;
        assert!(always.len() == 1 && (always[0] - held - s.compensation.interval).abs() < 1.5e-3, "{always:?}");
    }

    /// Runs the loop on 9° samples (1 ms at 1500 r/min) of the same cycle in every cylinder,
    /// read through `gain` and with the pistons `shift` late, for `seconds`.
    fn run(
        l: &mut PressureLoop,
        cycle: &Cycle,
        gain: &[f64; CYLINDERS],
        shift: &[f64; CYLINDERS],
        seconds: f64,
    ) -> Vec<PressureReport> {
        let s = settings();
        let mut reports = Vec::new();
        let samples = (seconds / 1e-3) as usize;
        for i in 0..samples {
            sample(l, cycle, gain, shift, i, &s);
            reports.extend(l.update(i as f64 * 1e-3, true, false, &[true; CYLINDERS], 5e-4, &s));
            assert!(l.cut.is_none() || s.cut_cycles > 0);
        }
        reports
    }

    #[test]
    fn the_loop_finds_gains_and_tdc_and_leaves_equal_cylinders_alone() {
        let cycle = Cycle::new(4.5e5, 6.0e3, -8.0 * DEG, 45.0 * DEG);
        let mut gain = [0.0; CYLINDERS];
        let mut shift = [0.0; CYLINDERS];
        gain[3] = 0.03;
        shift[7] = 0.5 * DEG;
        let mut l = PressureLoop::default();
        let reports = run(&mut l, &cycle, &gain, &shift, 0.7);
        assert_eq!(reports.len(), 2, "{reports:?}");
        let mean_gain = l.gain.iter().sum::<f64>() / CYLINDERS as f64;
        assert!((l.gain[3] / mean_gain - 1.03 * 20.0 / 20.03).abs() < 1e-3, "{:?}", l.gain);
        let mean_shift = l.shift.iter().sum::<f64>() / CYLINDERS as f64;
        assert!((l.shift[7] - mean_shift - 0.5 * DEG * 19.0 / 20.0).abs() < 0.02 * DEG, "{}", l.shift[7] / DEG);
        // the corrected estimates agree: hardly a step
        assert!(reports[0].cv < 1e-3, "{:?}", reports[0]);
        // within the 9° trapezoid's 0.2 % on a 0.5° shifted grid
        assert!(l.ratio.iter().all(|r| (r - 1.0).abs() < 3e-3), "{:?}", l.ratio);
        assert!(l.trim.iter().all(|t| t.abs() < 0.05 * DEG), "{:?}", l.trim);
    }

    /// Runs the cut-out calibration on synthetic cylinders whose sensors read `1 + gain[k]` of
    /// the pressure, whose TDCs lie at `shift[k]` and whose trapped pressure is `charge[k]` of
    /// the boost; returns the loop once every cut-out is done.
    fn calibrated(
        gain: &[f64; CYLINDERS],
        shift: &[f64; CYLINDERS],
        charge: &[f64; CYLINDERS],
        s: &PressureSettings,
    ) -> PressureLoop {
        let firing: [Cycle; CYLINDERS] =
            std::array::from_fn(|k| Cycle::new(4.5e5 * charge[k], 6.0e3, -8.0 * DEG, 45.0 * DEG));
        let motored: [Cycle; CYLINDERS] =
            std::array::from_fn(|k| Cycle::new(4.5e5 * charge[k], 0.0, -8.0 * DEG, 45.0 * DEG));
        let mut l = PressureLoop::default();
        let mut cut_seen = [false; CYLINDERS];
        for i in 0..(12.0 / 1e-3) as usize {
            let crank = (0.41 * DEG + i as f64 * 9.0 * DEG).rem_euclid(CYCLE);
            let command = l.command_ratio();
            let p: [f64; CYLINDERS] = std::array::from_fn(|k| {
                let cycle = if command[k] == 0.0 { &motored[k] } else { &firing[k] };
                (1.0 + gain[k]) * cycle.at(firing_angle(crank, k) - shift[k]) + 0.1e5 * k as f64
            });
            for k in 0..CYLINDERS {
                cut_seen[k] |= command[k] == 0.0;
                assert!(command.iter().filter(|&&r| r == 0.0).count() <= 1, "one cylinder at a time");
            }
            l.sample(crank, &p, 4.5e5, s.peg_window);
            l.update(i as f64 * 1e-3, true, false, &[true; CYLINDERS], FUEL, s);
        }
        assert!(cut_seen.iter().all(|&c| c), "{cut_seen:?}");
        assert!(l.cut_out_done(&[true; CYLINDERS]));
        l
    }

    const FUEL: f64 = 5e-4;

    fn test_gains() -> [f64; CYLINDERS] {
        std::array::from_fn(|k| 0.006 * ((k * 7) % 9) as f64 - 0.024)
    }

    fn relative(gain: &[f64; CYLINDERS]) -> [f64; CYLINDERS] {
        let mean = gain.iter().map(|g| 1.0 + g).sum::<f64>() / CYLINDERS as f64;
        std::array::from_fn(|k| (1.0 + gain[k]) / mean)
    }

    #[test]
    fn cut_outs_give_tdc_and_gains_from_motored_cycles() {
        // each cylinder in turn runs motored while it is cut out; the fit about TDC finds its
        // TDC and gain, here at 9° samples within 0.02° and 0.1 %
        let gain = test_gains();
        let shift: [f64; CYLINDERS] = std::array::from_fn(|k| 0.05 * DEG * ((k * 7) % 11) as f64 - 0.25 * DEG);
        let s = PressureSettings { cut_cycles: 3, ..settings() };
        let l = calibrated(&gain, &shift, &[1.0; CYLINDERS], &s);
        let expected = relative(&gain);
        let mean_shift = shift.iter().sum::<f64>() / CYLINDERS as f64;
        let fitted_mean = l.shift.iter().sum::<f64>() / CYLINDERS as f64;
        for k in 0..CYLINDERS {
            assert!((l.gain[k] - expected[k]).abs() < 1e-3, "{k}: {} vs {}", l.gain[k], expected[k]);
            let d = (l.shift[k] - fitted_mean) - (shift[k] - mean_shift);
            assert!(d.abs() < 0.02 * DEG, "{k}: {}", d / DEG);
            assert!(l.motored_fit[k].is_some_and(|f| f.condition < 1e3), "{:?}", l.motored_fit[k]);
        }
    }

    #[test]
    fn a_cylinder_just_cut_out_is_known_as_such_while_its_thermocouple_recovers() {
        let s = PressureSettings { cut_cycles: 3, ..settings() };
        let l = calibrated(&[0.0; CYLINDERS], &[0.0; CYLINDERS], &[1.0; CYLINDERS], &s);
        assert!(l.cut_end.iter().all(|e| e.is_finite()), "{:?}", l.cut_end);
        let last = (0..CYLINDERS).max_by(|&a, &b| l.cut_end[a].total_cmp(&l.cut_end[b])).unwrap();
        let end = l.cut_end[last];
        assert!(l.cut_recently(last, end + 1.0));
        // the governor relearns its speed pattern for an interval after the last cut-out
        assert!(l.relearning(end + 0.9 * s.compensation.interval));
        assert!(!l.cut_recently(last, end + CUT_TEMPERATURE_RECOVERY + 0.1));
        let first = (0..CYLINDERS).min_by(|&a, &b| l.cut_end[a].total_cmp(&l.cut_end[b])).unwrap();
        assert!(!l.cut_recently(first, end + CUT_TEMPERATURE_RECOVERY + 0.1));
    }

    #[test]
    fn the_engine_types_charge_pattern_is_not_read_as_sensor_gain() {
        // cylinders trapping the calibrated pattern's pressure: with the pattern the gains come
        // out as the sensors' own within 0.1 %; without it they carry the pattern
        let gain = test_gains();
        let charge: [f64; CYLINDERS] = std::array::from_fn(|k| charge_pattern(k, FUEL));
        let with = calibrated(
            &gain,
            &[0.0; CYLINDERS],
            &charge,
            &PressureSettings { cut_cycles: 3, charge_pattern: true, ..settings() },
        );
        let without = calibrated(&gain, &[0.0; CYLINDERS], &charge, &PressureSettings { cut_cycles: 3, ..settings() });
        let expected = relative(&gain);
        for k in 0..CYLINDERS {
            assert!((with.gain[k] - expected[k]).abs() < 1e-3, "{k}: {} vs {}", with.gain[k], expected[k]);
            let read = expected[k] * charge[k] / (0..CYLINDERS).map(|j| expected[j] * charge[j]).sum::<f64>()
                * CYLINDERS as f64;
            assert!((without.gain[k] - read).abs() < 1e-3, "{k}: {} vs {}", without.gain[k], read);
        }
    }

    #[test]
    fn a_loop_that_does_not_improve_returns_to_its_best_state() {
        // the synthetic cylinders do not answer the commands: cylinder 6 reads 4 % high as
        // long as the loop runs, its steps never improve the measure
        let cycle = Cycle::new(4.5e5, 6.0e3, -8.0 * DEG, 45.0 * DEG);
        let plant = Cycle::new(4.5e5, 6.24e3, -8.0 * DEG, 45.0 * DEG);
        let mut l = PressureLoop::default();
        let s = settings();
        let mut frozen_at = None;
        for i in 0..(20.0 / 1e-3) as usize {
            let crank = (0.41 * DEG + i as f64 * 9.0 * DEG).rem_euclid(CYCLE);
            let p: [f64; CYLINDERS] = std::array::from_fn(|k| {
                if k == 6 {
                    plant.at(firing_angle(crank, k))
                } else {
                    cycle.at(firing_angle(crank, k))
                }
            });
            l.sample(crank, &p, 4.5e5, s.peg_window);
            if let Some(r) = l.update(i as f64 * 1e-3, true, false, &[true; CYLINDERS], 5e-4, &s) {
                if r.backed_off {
                    frozen_at = Some(i);
                    break;
                }
                assert!(l.ratio[6] < 1.0, "the loop steps cylinder 6 down");
            }
        }
        assert!(frozen_at.is_some() && l.frozen);
        // the best measure was the first interval's, with ratio 1 everywhere
        assert!(l.ratio.iter().all(|&r| (r - 1.0).abs() < 1e-12), "{:?}", l.ratio);
        assert!(l.trim.iter().all(|&t| t.abs() < 1e-12));
        assert!(l.update(100.0, true, false, &[true; CYLINDERS], 5e-4, &s).is_none());
    }

    /// Every cylinder the same cycle but `hot`, which burns `excess` more heat.
    fn run_uneven(
        l: &mut PressureLoop,
        s: &PressureSettings,
        hot: usize,
        excess: f64,
        seconds: f64,
    ) -> Vec<PressureReport> {
        run_odd(l, s, hot, &Cycle::new(4.5e5, 6.0e3 * (1.0 + excess), -8.0 * DEG, 45.0 * DEG), seconds)
    }

    /// Every cylinder the same cycle but `odd`, which runs `plant`.
    fn run_odd(
        l: &mut PressureLoop,
        s: &PressureSettings,
        odd: usize,
        plant: &Cycle,
        seconds: f64,
    ) -> Vec<PressureReport> {
        run_odd_at(l, s, odd, plant, seconds, 5e-4)
    }

    /// `run_odd` at the governor's fuel demand `fuel`, kg.
    fn run_odd_at(
        l: &mut PressureLoop,
        s: &PressureSettings,
        odd: usize,
        plant: &Cycle,
        seconds: f64,
        fuel: f64,
    ) -> Vec<PressureReport> {
        let cycle = Cycle::new(4.5e5, 6.0e3, -8.0 * DEG, 45.0 * DEG);
        let mut reports = Vec::new();
        for i in 0..(seconds / 1e-3) as usize {
            let crank = (0.41 * DEG + i as f64 * 9.0 * DEG).rem_euclid(CYCLE);
            let p: [f64; CYLINDERS] =
                std::array::from_fn(|k| if k == odd { plant } else { &cycle }.at(firing_angle(crank, k)));
            l.sample(crank, &p, 4.5e5, s.peg_window);
            reports.extend(l.update(i as f64 * 1e-3, true, false, &[true; CYLINDERS], fuel, s));
        }
        reports
    }

    #[test]
    fn readings_within_the_start_band_move_nothing_and_two_above_it_start_the_loop() {
        let s = PressureSettings { start_band: 3e-3, start_band_half_load: 3e-3, ..settings() };
        // one cylinder 0.5 % high: a CV of the readings near 0.1 %, inside the band
        let mut l = PressureLoop::default();
        let reports = run_uneven(&mut l, &s, 6, 0.005, 3.0);
        assert!(
            reports.len() >= 5 && reports.iter().all(|r| r.within_start_band && r.cv < s.start_band),
            "{reports:?}"
        );
        assert!(!l.started && l.ratio.iter().all(|&r| r == 1.0) && l.trim.iter().all(|&t| t == 0.0));
        assert!(!l.relearning(3.0), "nothing moved, nothing to relearn");
        // one 2.5 % high (CV near 0.55 %): the first interval above the band waits for the second,
        // then it steps
        let mut l = PressureLoop::default();
        let reports = run_uneven(&mut l, &s, 6, 0.025, 1.0);
        assert!(reports[0].within_start_band && reports[0].cv > s.start_band, "{reports:?}");
        assert!(reports[0].cv < CLEAR_OF_BAND * s.start_band, "{reports:?}");
        assert!(!reports[1].within_start_band && l.started && l.ratio[6] < 1.0, "{reports:?} {:?}", l.ratio);
        // one 10 % high (CV above 2 %): it steps at once
        let mut l = PressureLoop::default();
        let reports = run_uneven(&mut l, &s, 6, 0.1, 0.7);
        assert!(!reports[0].within_start_band && l.ratio[6] < 1.0, "{reports:?} {:?}", l.ratio);
    }

    #[test]
    fn readings_between_the_bands_start_the_loop_from_half_load_up_only() {
        let s = PressureSettings { start_band: 3e-3, start_band_half_load: 2e-3, ..settings() };
        let (quarter, half) = (charge_pattern_table::FUEL[0], charge_pattern_table::FUEL[1]);
        assert_eq!(s.start_band_at(0.5 * quarter), 3e-3);
        assert!((s.start_band_at(0.5 * (quarter + half)) - 2.5e-3).abs() < 1e-12);
        assert_eq!(s.start_band_at(2.0 * half), 2e-3);
        // one cylinder burning 1.15 % more heat: the readings' CV near 0.25 %
        let hot = Cycle::new(4.5e5, 6.0e3 * 1.0115, -8.0 * DEG, 45.0 * DEG);
        let mut l = PressureLoop::default();
        let reports = run_odd_at(&mut l, &s, 6, &hot, 2.0, quarter);
        assert!(reports.len() >= 4, "{reports:?}");
        assert!(reports.iter().all(|r| r.within_start_band && r.cv > 2e-3 && r.cv < 3e-3), "{reports:?}");
        assert!(!l.started && l.ratio.iter().all(|&r| r == 1.0));
        let mut l = PressureLoop::default();
        let reports = run_odd_at(&mut l, &s, 6, &hot, 1.0, half);
        assert!(reports[0].within_start_band && !reports[1].within_start_band, "{reports:?}");
        assert!(l.started && l.ratio[6] < 1.0, "{reports:?} {:?}", l.ratio);
    }

    #[test]
    fn a_phasing_spread_beyond_its_band_moves_the_trims_alone() {
        // one cylinder burning 1.5° late: the CA50 readings' spread is near 0.33°, the IMEP
        // readings' CV within the start band
        let s =
            PressureSettings { start_band: 3e-3, start_band_half_load: 3e-3, phasing_band: 0.2 * DEG, ..settings() };
        let late = Cycle::new(4.5e5, 6.0e3, -6.5 * DEG, 45.0 * DEG);
        let mut l = PressureLoop::default();
        let reports = run_odd(&mut l, &s, 6, &late, 1.3);
        assert!(reports.len() >= 3, "{reports:?}");
        assert!(reports.iter().all(|r| r.cv < s.start_band), "{reports:?}");
        assert!((reports[0].ca50_spread - 1.5 * DEG * 19f64.sqrt() / 20.0).abs() < 0.1 * DEG, "{reports:?}");
        // two intervals beyond the band in a row: the first waits, the second trims
        assert!(reports[0].within_start_band && !reports[1].within_start_band && reports[1].trims_only, "{reports:?}");
        assert!(l.trim[6] > 0.0 && l.trim.iter().enumerate().all(|(k, &t)| k == 6 || t < 0.0), "{:?}", l.trim);
        assert!(l.ratio.iter().all(|&r| r == 1.0), "the fuel ratios wait: {:?}", l.ratio);
        // with the band at 0 the trims wait for the IMEP readings, which stay within theirs
        let mut l = PressureLoop::default();
        let reports = run_odd(&mut l, &PressureSettings { phasing_band: 0.0, ..s }, 6, &late, 1.3);
        assert!(reports.iter().all(|r| r.within_start_band), "{reports:?}");
        assert!(l.trim.iter().all(|&t| t == 0.0) && l.ratio.iter().all(|&r| r == 1.0));
    }

    #[test]
    fn a_shielded_cylinder_gets_no_fuel_and_no_trim() {
        let mut l = PressureLoop { trim: [0.01; CYLINDERS], ..PressureLoop::default() };
        l.trim[0] = 0.02;
        let mut active = [true; CYLINDERS];
        active[4] = false;
        assert!(l.update(0.0, false, false, &active, 5e-4, &settings()).is_none());
        assert_eq!(l.ratio[4], 0.0);
        assert_eq!(l.trim[4], 0.0);
        assert!((l.ratio.iter().sum::<f64>() - 19.0).abs() < 1e-9);
        assert!(l.trim.iter().sum::<f64>().abs() < 1e-12);
    }
}

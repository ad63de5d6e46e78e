//! One FMU instance: the call-sequence checks, argument validation and bookkeeping of every FMI
//! function, in safe Rust. `api` turns C arguments into the slices these methods take.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};
use signals::{Access, Causality, Values, VarType, Variability, Variable};

use crate::clock::Clock;
use crate::ffi::Status;
use crate::fmu_state;
use crate::logger::Logger;
use crate::model::Model;
use crate::state_machine::{Call, ModelState};

/// Everything an FMU state captures: the call-sequence state, every variable, the model, time.
#[derive(Clone, Serialize, Deserialize)]
#[serde(bound = "M: Model")]
pub struct SimulationState<M> {
    pub state: ModelState,
    pub values: Values,
    pub model: M,
    pub clock: Clock,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub terminated: bool,
}

impl<M: Model> SimulationState<M> {
    fn fresh() -> Self {
        let values = M::interface().start_values();
        let model = M::instantiate(&values);
        SimulationState {
            state: ModelState::Instantiated,
            values,
            model,
            clock: Clock::new(0.0),
            start_time: 0.0,
            stop_time: None,
            terminated: false,
        }
    }
}

/// Tag of a live instance, checked on every call to catch stale or foreign pointers early.
const LIVE: u64 = 0x4355_435f_464d_5532; // "CUC_FMU2"

pub struct Instance<M: Model> {
    tag: u64,
    pub log: Logger,
    pub resources: Option<PathBuf>,
    pub sim: SimulationState<M>,
    /// FMU states handed to the master, owned by this instance until freed.
    saved: Vec<*mut SimulationState<M>>,
}

// SAFETY: the raw pointers in `saved` are boxes this instance owns exclusively.
unsafe impl<M: Model> Send for Instance<M> {}

pub type CallResult = Result<Status, Status>;

/// How many of the master's value references from `vrs[0]` on continue the block of `access`
/// (`Access::block`): each one more than the last, at most to the block's end.
#[inline]
fn block_length(access: &Access, vrs: &[u32]) -> usize {
    let most = (access.block as usize).min(vrs.len());
    // the common case, the whole rest of the block, in one branch-free (vectorized) pass
    let first = vrs[0];
    if vrs[..most].iter().zip(0u32..).fold(true, |whole, (vr, j)| whole & (*vr == first.wrapping_add(j))) {
        return most;
    }
    let mut len = 1;
    while len < most && vrs[len] == first.wrapping_add(len as u32) {
        len += 1;
    }
    len
}

impl<M: Model> Instance<M> {
    pub fn new(log: Logger, resources: Option<PathBuf>) -> Self {
        Instance { tag: LIVE, log, resources, sim: SimulationState::fresh(), saved: Vec::new() }
    }

    pub fn is_live(&self) -> bool {
        self.tag == LIVE
    }

    pub fn mark_freed(&mut self) {
        self.tag = 0;
    }

    pub fn state(&self) -> ModelState {
        self.sim.state
    }

    /// Refuses `function` with fmi2Error when the call sequence does not allow it now.
    pub fn check(&self, call: Call, function: &str) -> Result<(), Status> {
        if self.log.wants(Status::Ok, "logCalls") {
            self.log.info("logCalls", &format!("{function} in state {}", self.sim.state.name()));
        }
        if self.sim.state == ModelState::Fatal {
            self.log.error(Status::Error, &format!("{function}: the instance had a fatal error; only fmi2FreeInstance is allowed"));
            return Err(Status::Error);
        }
        if !call.is_allowed_in(self.sim.state) {
            self.log.error(
                Status::Error,
                &format!("{function} is not allowed in state {} (FMI 2.0 co-simulation call sequence)", self.sim.state.name()),
            );
            return Err(Status::Error);
        }
        Ok(())
    }

    /// Logs and returns an error that leaves the instance as it was.
    pub fn refuse(&self, function: &str, message: &str) -> Status {
        self.log.error(Status::Error, &format!("{function}: {message}"));
        Status::Error
    }

    /// Puts the instance into the Fatal state after a panic or broken invariant.
    pub fn fatal(&mut self, function: &str, message: &str) -> Status {
        self.sim.state = ModelState::Fatal;
        self.log.error(Status::Fatal, &format!("{function}: internal error, the instance cannot continue: {message}"));
        Status::Fatal
    }

    // ---- common functions ----------------------------------------------------------------------

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> CallResult {
        self.check(Call::SetDebugLogging, "fmi2SetDebugLogging")?;
        self.log.set_debug_logging(on, categories).map_err(|m| self.refuse("fmi2SetDebugLogging", &m))?;
        Ok(Status::Ok)
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> CallResult {
        const F: &str = "fmi2SetupExperiment";
        self.check(Call::SetupExperiment, F)?;
        if !start.is_finite() {
            return Err(self.refuse(F, &format!("startTime {start} is not finite")));
        }
        if let Some(stop) = stop {
            if !stop.is_finite() || stop < start {
                return Err(self.refuse(F, &format!("stopTime {stop} is not a finite time after startTime {start}")));
            }
        }
        self.sim.start_time = start;
        self.sim.stop_time = stop;
        self.sim.clock = Clock::new(start);
        Ok(Status::Ok)
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.check(Call::EnterInitializationMode, "fmi2EnterInitializationMode")?;
        self.sim.state = ModelState::InitializationMode;
        Ok(Status::Ok)
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        const F: &str = "fmi2ExitInitializationMode";
        self.check(Call::ExitInitializationMode, F)?;
        let sim = &mut self.sim;
        match sim.model.initialize(&mut sim.values, sim.start_time, &self.log) {
            Ok(status) => {
                self.check_outputs_finite(F)?;
                self.sim.state = ModelState::StepComplete;
                Ok(status)
            }
            Err(message) => {
                self.sim.state = ModelState::Error;
                Err(self.refuse(F, &message))
            }
        }
    }

    pub fn terminate(&mut self) -> CallResult {
        self.check(Call::Terminate, "fmi2Terminate")?;
        self.sim.state = ModelState::Terminated;
        Ok(Status::Ok)
    }

    pub fn reset(&mut self) -> CallResult {
        self.check(Call::Reset, "fmi2Reset")?;
        self.sim = SimulationState::fresh();
        Ok(Status::Ok)
    }

    // ---- getting and setting variables ---------------------------------------------------------

    fn lookup(&self, function: &str, vr: u32, t: VarType) -> Result<&'static Variable, Status> {
        match M::interface().variable(vr) {
            Some(v) if v.var_type() == t => Ok(v),
            Some(v) => Err(self.refuse(
                function,
                &format!("value reference {vr} is {} of type {:?}, not {:?}", v.name, v.var_type(), t),
            )),
            None => Err(self.refuse(
                function,
                &format!("unknown value reference {vr} (no such variable in {})", M::interface().info.model_name),
            )),
        }
    }

    /// Reads block by block (`Access::block`): a master asking for a cylinder array in
    /// value-reference order gets it in one copy.
    fn get<T: Copy>(&self, function: &str, t: VarType, vrs: &[u32], out: &mut [T], read: impl Fn(&Values, usize, &mut [T])) -> CallResult {
        self.check(Call::Get, function)?;
        let access = &M::interface().access;
        let mut i = 0;
        while i < vrs.len() {
            match access.get(vrs[i] as usize) {
                Some(a) if a.var_type == t => {
                    let len = block_length(a, &vrs[i..]);
                    read(&self.sim.values, a.slot as usize, &mut out[i..i + len]);
                    i += len;
                }
                _ => {
                    // the full lookup explains what is wrong
                    self.lookup(function, vrs[i], t)?;
                    i += 1;
                }
            }
        }
        Ok(Status::Ok)
    }

    pub fn get_real(&self, vrs: &[u32], out: &mut [f64]) -> CallResult {
        self.get("fmi2GetReal", VarType::Real, vrs, out, |values, slot, out| out.copy_from_slice(&values.real[slot..slot + out.len()]))
    }

    pub fn get_integer(&self, vrs: &[u32], out: &mut [i32]) -> CallResult {
        self.get("fmi2GetInteger", VarType::Integer, vrs, out, |values, slot, out| out.copy_from_slice(&values.integer[slot..slot + out.len()]))
    }

    /// Booleans travel as fmi2Boolean (C int: 0 false, anything else true).
    pub fn get_boolean(&self, vrs: &[u32], out: &mut [i32]) -> CallResult {
        self.get("fmi2GetBoolean", VarType::Boolean, vrs, out, |values, slot, out| {
            let n = out.len();
            for (o, b) in out.iter_mut().zip(&values.boolean[slot..slot + n]) {
                *o = *b as i32;
            }
        })
    }

    /// Whether `v` may be written now (FMI 2.0 section 4.2.4: inputs and tunable parameters
    /// during stepping, anything with a start value before initialization ends).
    fn check_writable(&self, function: &str, v: &Variable) -> Result<(), Status> {
        let before_init_end = matches!(self.sim.state, ModelState::Instantiated | ModelState::InitializationMode);
        match v.causality {
            Causality::Output | Causality::Local => Err(self.refuse(
                function,
                &format!("{} is {}; only inputs and parameters can be set", v.name, if v.causality == Causality::Output { "an output" } else { "a local variable" }),
            )),
            Causality::Parameter if v.variability == Variability::Fixed && !before_init_end => Err(self.refuse(
                function,
                &format!("{} is a fixed parameter; it can only be set before fmi2ExitInitializationMode", v.name),
            )),
            _ => Ok(()),
        }
    }

    fn check_range(&self, function: &str, v: &Variable, value: f64) -> Result<(), Status> {
        if !value.is_finite() {
            return Err(self.refuse(function, &format!("{} = {value} is not a finite number", v.name)));
        }
        let (min, max) = (v.signal.min.unwrap_or(f64::NEG_INFINITY), v.signal.max.unwrap_or(f64::INFINITY));
        if value < min || value > max {
            let unit = v.signal.unit.map(|u| u.name).unwrap_or("");
            return Err(self.refuse(
                function,
                &format!("{} = {value} {unit} is outside its physical range [{min}, {max}]", v.name),
            ));
        }
        Ok(())
    }

    /// Validates every value before writing any, so a refused call changes nothing. The checks
    /// run block by block (`Access::block`) on the compact access table, the writes copy whole
    /// blocks; a refusal is explained from the full variable.
    fn set<T: Copy + Into<f64>>(&mut self, function: &str, t: VarType, vrs: &[u32], values: &[T], write: impl Fn(&mut Values, usize, &[T])) -> CallResult {
        self.check(Call::Set, function)?;
        let access = &M::interface().access;
        let before_init_end = matches!(self.sim.state, ModelState::Instantiated | ModelState::InitializationMode);
        // the common case without a branch per value; the explaining checks only when it fails
        let mut fine = true;
        let mut i = 0;
        while i < vrs.len() {
            let Some(a) = access.get(vrs[i] as usize) else {
                fine = false;
                break;
            };
            let len = block_length(a, &vrs[i..]);
            // min and max are finite: NaN and infinities fail the range test
            let in_range = values[i..i + len].iter().fold(true, |ok, v| {
                let x: f64 = (*v).into();
                ok & (x >= a.min) & (x <= a.max)
            });
            fine &= (a.var_type == t) & (if before_init_end { a.settable } else { a.tunable }) & in_range;
            i += len;
        }
        if !fine {
            for (vr, value) in vrs.iter().zip(values) {
                let v = self.lookup(function, *vr, t)?;
                self.check_writable(function, v)?;
                self.check_range(function, v, (*value).into())?;
            }
        }
        let mut i = 0;
        while i < vrs.len() {
            let a = &access[vrs[i] as usize];
            let len = block_length(a, &vrs[i..]);
            write(&mut self.sim.values, a.slot as usize, &values[i..i + len]);
            i += len;
        }
        Ok(Status::Ok)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        self.set("fmi2SetReal", VarType::Real, vrs, values, |store, slot, x| store.real[slot..slot + x.len()].copy_from_slice(x))
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        self.set("fmi2SetInteger", VarType::Integer, vrs, values, |store, slot, x| store.integer[slot..slot + x.len()].copy_from_slice(x))
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        self.set("fmi2SetBoolean", VarType::Boolean, vrs, values, |store, slot, x| {
            for (b, v) in store.boolean[slot..slot + x.len()].iter_mut().zip(x) {
                *b = *v != 0;
            }
        })
    }

    /// The FMUs have no String variables: any value reference is unknown.
    pub fn string_access(&self, function: &str, vrs: &[u32], call: Call) -> CallResult {
        self.check(call, function)?;
        match vrs.first() {
            None => Ok(Status::Ok),
            Some(vr) => Err(self.refuse(function, &format!("unknown value reference {vr} (the model has no String variables)"))),
        }
    }

    // ---- co-simulation -------------------------------------------------------------------------

    fn check_outputs_finite(&mut self, function: &str) -> Result<(), Status> {
        // only what the model computes (inputs and parameters were checked when set); x·0 is 0
        // for every finite x and NaN otherwise, and four running sums of it vectorize
        let real = &self.sim.values.real;
        let runs = &M::interface().computed_reals;
        let mut sums = [0.0f64; 4];
        for run in runs {
            let mut chunks = real[run.clone()].chunks_exact(4);
            for chunk in &mut chunks {
                for i in 0..4 {
                    sums[i] += chunk[i] * 0.0;
                }
            }
            for (i, x) in chunks.remainder().iter().enumerate() {
                sums[i] += x * 0.0;
            }
        }
        if sums.iter().sum::<f64>() == 0.0 {
            return Ok(());
        }
        if let Some(slot) = runs.iter().flat_map(|run| run.clone()).find(|&slot| !real[slot].is_finite()) {
            let name = M::interface()
                .variables
                .iter()
                .find(|v| v.var_type() == VarType::Real && v.slot == slot)
                .map(|v| v.name.as_str())
                .unwrap_or("?");
            self.sim.state = ModelState::Error;
            return Err(self.refuse(function, &format!("the model computed a non-finite value for {name}")));
        }
        Ok(())
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        const F: &str = "fmi2DoStep";
        self.check(Call::DoStep, F)?;
        if !(h.is_finite() && h > 0.0) {
            return Err(self.refuse(F, &format!("communicationStepSize {h} must be positive and finite")));
        }
        if !self.sim.clock.agrees_with(t, h) {
            return Err(self.refuse(
                F,
                &format!("currentCommunicationPoint {t} is not the FMU's time {}", self.sim.clock.now()),
            ));
        }
        let next = self.sim.clock.after(h);
        if let Some(stop) = self.sim.stop_time {
            if next > stop + 1e-9 * stop.abs().max(1.0) {
                return Err(self.refuse(F, &format!("a step to {next} s passes the stop time {stop} s")));
            }
        }
        let sim = &mut self.sim;
        let now = sim.clock.now();
        match sim.model.do_step(&mut sim.values, now, h, &self.log) {
            Ok(status) => {
                self.check_outputs_finite(F)?;
                self.sim.clock.advance(h);
                Ok(status)
            }
            Err(message) => {
                self.sim.state = ModelState::Error;
                Err(self.refuse(F, &format!("at t = {now} s: {message}")))
            }
        }
    }

    pub fn last_successful_time(&self) -> Result<f64, Status> {
        self.check(Call::GetStatus, "fmi2GetRealStatus")?;
        Ok(self.sim.clock.now())
    }

    pub fn terminated(&self) -> Result<bool, Status> {
        self.check(Call::GetStatus, "fmi2GetBooleanStatus")?;
        Ok(self.sim.terminated || self.sim.state == ModelState::Terminated)
    }

    /// A function this FMU does not provide (capability flags false): fmi2Error with a reason.
    pub fn unsupported(&self, function: &str, reason: &str) -> Status {
        if let Err(status) = self.check(Call::Unsupported, function) {
            return status;
        }
        self.refuse(function, reason)
    }

    // ---- FMU state -----------------------------------------------------------------------------

    fn owns(&self, state: *mut SimulationState<M>) -> bool {
        !state.is_null() && self.saved.contains(&state)
    }

    /// fmi2GetFMUstate: a new state, or `existing` overwritten when it is one of ours.
    pub fn get_fmu_state(&mut self, existing: *mut SimulationState<M>) -> Result<*mut SimulationState<M>, Status> {
        self.check(Call::FmuState, "fmi2GetFMUstate")?;
        if self.owns(existing) {
            // SAFETY: `existing` is a live box owned by this instance.
            unsafe { *existing = self.sim.clone() };
            return Ok(existing);
        }
        let state = Box::into_raw(Box::new(self.sim.clone()));
        self.saved.push(state);
        Ok(state)
    }

    pub fn set_fmu_state(&mut self, state: *mut SimulationState<M>) -> CallResult {
        const F: &str = "fmi2SetFMUstate";
        self.check(Call::FmuState, F)?;
        if !self.owns(state) {
            return Err(self.refuse(F, "the FMU state was not created by this instance, or was freed"));
        }
        // SAFETY: `state` is a live box owned by this instance.
        self.sim = unsafe { (*state).clone() };
        Ok(Status::Ok)
    }

    pub fn free_fmu_state(&mut self, state: *mut SimulationState<M>) -> CallResult {
        const F: &str = "fmi2FreeFMUstate";
        self.check(Call::FmuState, F)?;
        if state.is_null() {
            return Ok(Status::Ok);
        }
        if !self.owns(state) {
            return Err(self.refuse(F, "the FMU state was not created by this instance, or was already freed"));
        }
        self.saved.retain(|s| *s != state);
        // SAFETY: removed from `saved`, so this is the only owner.
        drop(unsafe { Box::from_raw(state) });
        Ok(Status::Ok)
    }

    pub fn serialize_fmu_state(&self, function: &str, state: *mut SimulationState<M>) -> Result<Vec<u8>, Status> {
        self.check(Call::FmuState, function)?;
        if !self.owns(state) {
            return Err(self.refuse(function, "the FMU state was not created by this instance, or was freed"));
        }
        // SAFETY: `state` is a live box owned by this instance.
        fmu_state::encode(unsafe { &*state }).map_err(|m| self.refuse(function, &m))
    }

    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<*mut SimulationState<M>, Status> {
        const F: &str = "fmi2DeSerializeFMUstate";
        self.check(Call::FmuState, F)?;
        let decoded = fmu_state::decode::<M>(bytes).map_err(|m| self.refuse(F, &m))?;
        let state = Box::into_raw(Box::new(decoded));
        self.saved.push(state);
        Ok(state)
    }
}

impl<M: Model> Drop for Instance<M> {
    fn drop(&mut self) {
        for state in self.saved.drain(..) {
            // SAFETY: every pointer in `saved` is a box owned by this instance.
            drop(unsafe { Box::from_raw(state) });
        }
    }
}

//! What a model provides to the runtime: a plain struct holding its state, stepped between
//! communication points, reading inputs and parameters from and writing outputs to [`Values`].

use serde::de::DeserializeOwned;
use serde::Serialize;
use signals::{Interface, Values};

use crate::ffi::Status;
use crate::logger::Logger;

pub trait Model: Clone + Send + Serialize + DeserializeOwned + 'static {
    /// The model's variable table.
    fn interface() -> &'static Interface;

    /// A model at instantiation, with every variable at its start value.
    fn instantiate(values: &Values) -> Self;

    /// fmi2ExitInitializationMode: parameters and inputs are set; compute the initial outputs.
    fn initialize(&mut self, values: &mut Values, start_time: f64, log: &Logger) -> Result<Status, String>;

    /// Advances the model from `time` by `step` seconds. Returns Ok or Warning; an `Err`
    /// becomes fmi2Error with its message in the log.
    fn do_step(&mut self, values: &mut Values, time: f64, step: f64, log: &Logger) -> Result<Status, String>;

    /// Checks a model state restored from bytes beyond what decoding guarantees.
    fn validate(&self) -> Result<(), String> {
        Ok(())
    }
}

//! The engine model as the FMI runtime sees it: interface, initialization and stepping.
//!
//! The crank-angle-resolved physics (the plant issue) is not in yet: the model keeps its
//! interface and reports its outputs at their start values.

use fmi_export::{Logger, Model, Status};
use serde::{Deserialize, Serialize};
use signals::{Interface, Values};

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct EngineModel {}

impl Model for EngineModel {
    fn interface() -> &'static Interface {
        signals::engine::interface()
    }

    fn instantiate(_values: &Values) -> Self {
        EngineModel {}
    }

    fn initialize(&mut self, _values: &mut Values, _start_time: f64, _log: &Logger) -> Result<Status, String> {
        Ok(Status::Ok)
    }

    fn do_step(&mut self, _values: &mut Values, _time: f64, _step: f64, _log: &Logger) -> Result<Status, String> {
        Ok(Status::Ok)
    }
}

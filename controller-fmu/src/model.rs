//! The controller as the FMI runtime sees it: interface, initialization and stepping.
//!
//! The control functions of the paper's Figure 12 (the controller issue) are not in yet: the
//! model keeps its interface and reports its outputs at their start values.

use fmi_export::{Logger, Model, Status};
use serde::{Deserialize, Serialize};
use signals::{Interface, Values};

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct ControllerModel {}

impl Model for ControllerModel {
    fn interface() -> &'static Interface {
        signals::controller::interface()
    }

    fn instantiate(_values: &Values) -> Self {
        ControllerModel {}
    }

    fn initialize(&mut self, _values: &mut Values, _start_time: f64, _log: &Logger) -> Result<Status, String> {
        Ok(Status::Ok)
    }

    fn do_step(&mut self, _values: &mut Values, _time: f64, _step: f64, _log: &Logger) -> Result<Status, String> {
        Ok(Status::Ok)
    }
}

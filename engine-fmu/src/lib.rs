//! The CHD622V20 engine plant FMU (model `CHD622V20_Engine`).
//!
//! The model struct holds the plant state; the FMI 2.0 layer around it comes from `fmi-export`.

pub mod model;

pub use model::EngineModel;

fmi_export::export_fmi2!(crate::EngineModel);

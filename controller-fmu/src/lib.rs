//! The cylinder uniformity controller FMU (model `CUC_Controller`).
//!
//! The model struct holds the controller state; the FMI 2.0 layer around it comes from
//! `fmi-export`.

pub mod model;

pub use model::ControllerModel;

fmi_export::export_fmi2!(crate::ControllerModel);

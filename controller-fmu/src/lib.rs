//! The cylinder uniformity controller FMU (model `CUC_Controller`), after the paper's Figure 12.
//!
//! The model struct holds the controller state; the FMI 2.0 layer around it comes from
//! `fmi-export`. One module per controller function.

pub mod balance_observer;
pub mod charge_pattern_table;
pub mod crank_orders;
pub mod cycle_speed;
pub mod exhaust_analysis;
pub mod exhaust_pattern_table;
pub mod fuel_compensation;
pub mod governor;
pub mod injection_map;
pub mod misfire;
pub mod model;
pub mod pressure_analysis;
pub mod pressure_loop;
pub mod rail_control;
#[cfg(test)]
mod ring_shaft;
pub mod speed_signature_table;
pub mod speed_stage;
pub mod synchronous_speed;
pub mod table;
pub mod tooth_spacing;
pub mod work_estimate;

pub use model::ControllerModel;

fmi_export::export_fmi2!(crate::ControllerModel);

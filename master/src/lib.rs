//! The native co-simulation master: FMI 2.0 co-simulation FMUs loaded through the `fmi` crate
//! and wired by variable name (`coupling`), used by the benchmark and the scenario runner.

pub mod coupling;
pub mod operating_point;
pub mod scenario;

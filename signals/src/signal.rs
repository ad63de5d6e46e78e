//! One row of the signal table: a scalar or a per-cylinder vector of FMI variables.

use crate::units::Unit;

/// FMI 2.0 base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Local,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial` attribute; derived from the causality (inputs and parameters are `exact`,
/// outputs and locals `calculated`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Calculated,
}

/// Start value(s) of a signal: one value for all elements, or one per element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    Real(f64),
    Reals(&'static [f64]),
    Integer(i32),
    Boolean(bool),
}

/// A named signal of the interface: `count` = 1 gives the scalar `name`, `count` = 20 gives
/// `name[1]` .. `name[20]`, one per cylinder (A1..A10, B1..B10).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Signal {
    pub name: &'static str,
    pub count: usize,
    pub var_type: VarType,
    /// For per-cylinder signals `{cyl}` is replaced by the cylinder name, for tables `{i}` by the
    /// breakpoint number.
    pub description: &'static str,
    pub unit: Option<Unit>,
    pub start: Start,
    /// Physical range; a value outside it is rejected by `fmi2Set*`.
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl Signal {
    /// A scalar Real signal.
    pub const fn real(name: &'static str, unit: Unit, start: f64, description: &'static str) -> Self {
        Signal {
            name,
            count: 1,
            var_type: VarType::Real,
            description,
            unit: Some(unit),
            start: Start::Real(start),
            min: None,
            max: None,
        }
    }

    /// A scalar Integer signal.
    pub const fn integer(name: &'static str, start: i32, description: &'static str) -> Self {
        Signal {
            name,
            count: 1,
            var_type: VarType::Integer,
            description,
            unit: None,
            start: Start::Integer(start),
            min: None,
            max: None,
        }
    }

    /// A scalar Boolean signal.
    pub const fn boolean(name: &'static str, start: bool, description: &'static str) -> Self {
        Signal {
            name,
            count: 1,
            var_type: VarType::Boolean,
            description,
            unit: None,
            start: Start::Boolean(start),
            min: None,
            max: None,
        }
    }

    /// The same signal, one per cylinder.
    pub const fn per_cylinder(mut self) -> Self {
        self.count = crate::cylinders::CYLINDERS;
        self
    }

    /// The same signal as a table of `values.len()` breakpoints `name[1]`..`name[n]` with these
    /// start values; `{i}` in the description becomes the breakpoint number.
    pub const fn table(mut self, values: &'static [f64]) -> Self {
        self.count = values.len();
        self.start = Start::Reals(values);
        self
    }

    /// The same signal with per-cylinder start values.
    pub const fn starts(mut self, values: &'static [f64]) -> Self {
        self.start = Start::Reals(values);
        self
    }

    /// The same signal with a physical range.
    pub const fn range(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
        self
    }

    /// Name of element `i` (0-based) as FMI structured naming spells it.
    pub fn element_name(&self, i: usize) -> String {
        if self.count == 1 {
            self.name.to_string()
        } else {
            format!("{}[{}]", self.name, i + 1)
        }
    }

    /// Description of element `i` (0-based), naming its cylinder.
    pub fn element_description(&self, i: usize) -> String {
        if self.count == 1 {
            self.description.to_string()
        } else {
            self.description.replace("{cyl}", &crate::cylinders::cylinder_name(i)).replace("{i}", &(i + 1).to_string())
        }
    }

    /// Start value of element `i` as f64 (Integer and Boolean converted).
    pub fn element_start(&self, i: usize) -> f64 {
        match self.start {
            Start::Real(v) => v,
            Start::Reals(values) => values[i],
            Start::Integer(v) => v as f64,
            Start::Boolean(v) => {
                if v {
                    1.0
                } else {
                    0.0
                }
            }
        }
    }
}

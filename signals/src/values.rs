//! Storage of every variable's current value, one vector per FMI type, addressed by [`Port`].

use serde::{Deserialize, Serialize};

use crate::interface::Port;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Values {
    pub real: Vec<f64>,
    pub integer: Vec<i32>,
    pub boolean: Vec<bool>,
}

impl Values {
    #[inline]
    pub fn reals(&self, port: Port) -> &[f64] {
        &self.real[port.first_slot..port.first_slot + port.count]
    }

    #[inline]
    pub fn reals_mut(&mut self, port: Port) -> &mut [f64] {
        &mut self.real[port.first_slot..port.first_slot + port.count]
    }

    #[inline]
    pub fn real(&self, port: Port) -> f64 {
        self.real[port.first_slot]
    }

    #[inline]
    pub fn set_real(&mut self, port: Port, value: f64) {
        self.real[port.first_slot] = value;
    }

    #[inline]
    pub fn integers(&self, port: Port) -> &[i32] {
        &self.integer[port.first_slot..port.first_slot + port.count]
    }

    #[inline]
    pub fn integers_mut(&mut self, port: Port) -> &mut [i32] {
        &mut self.integer[port.first_slot..port.first_slot + port.count]
    }

    #[inline]
    pub fn integer(&self, port: Port) -> i32 {
        self.integer[port.first_slot]
    }

    #[inline]
    pub fn boolean(&self, port: Port) -> bool {
        self.boolean[port.first_slot]
    }

    #[inline]
    pub fn set_boolean(&mut self, port: Port, value: bool) {
        self.boolean[port.first_slot] = value;
    }
}

//! Test support: a shaft read through the flywheel's 120-tooth ring as the plant delivers it to
//! the ECU (engine-fmu/src/toothed_wheel.rs): each edge at its nominal angle plus a fixed error,
//! the tooth speed the nominal pitch over the time between the last two edges, the angle clock
//! running on from the last edge at that speed and held at the next edge's nominal angle.

use crate::synchronous_speed::{PITCH, TEETH};

pub struct RingShaft<F: Fn(f64) -> f64> {
    /// each edge's position error, rad
    pub edge_error: Vec<f64>,
    /// the shaft's speed over `omega` by its true angle (rad, unwrapped)
    shape: F,
    omega: f64,
    step: f64,
    theta: f64,
    pub time: f64,
    next: usize,
    last: usize,
    last_edge_time: f64,
    tooth_speed: f64,
}

impl<F: Fn(f64) -> f64> RingShaft<F> {
    /// A fixed pseudo-random ring of `edge_sd` rad rms (closed: zero mean) on a shaft turning at
    /// `omega`·`shape(θ)`, integrated in steps of `step` s.
    pub fn new(edge_sd: f64, omega: f64, step: f64, shape: F) -> Self {
        let mut e: Vec<f64> = (0..TEETH).map(|i| ((i as f64 * 12.9898).sin() * 43758.5453).fract() - 0.5).collect();
        let mean = e.iter().sum::<f64>() / TEETH as f64;
        let rms = (e.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / TEETH as f64).sqrt();
        e.iter_mut().for_each(|x| *x = (*x - mean) / rms * edge_sd);
        RingShaft {
            edge_error: e,
            shape,
            omega,
            step,
            theta: 0.0,
            time: 0.0,
            next: 1,
            last: 0,
            last_edge_time: 0.0,
            tooth_speed: omega,
        }
    }

    /// One step of the shaft; returns the ECU's angle clock (rad, [0, 4π)) and tooth speed.
    pub fn advance(&mut self) -> (f64, f64) {
        let edge_angle = |j: usize| j as f64 * PITCH + self.edge_error[j % TEETH];
        let dtheta = self.omega * (self.shape)(self.theta) * self.step;
        while edge_angle(self.next) < self.theta + dtheta {
            let crossing = self.time + (edge_angle(self.next) - self.theta) / dtheta * self.step;
            self.tooth_speed = PITCH / (crossing - self.last_edge_time);
            self.last_edge_time = crossing;
            self.last = self.next;
            self.next += 1;
        }
        self.theta += dtheta;
        self.time += self.step;
        let run = (self.tooth_speed * (self.time - self.last_edge_time)).min(PITCH);
        ((self.last % (2 * TEETH)) as f64 * PITCH + run, self.tooth_speed)
    }
}

//! The controller and the plant coupled in one process, without FMI, for calibration and quick
//! experiments: every controller output that is an engine input, and every engine output that
//! is a controller input, is copied at each communication point.
//!
//! `cargo run --release -p controller-fmu --example pair -- LOAD_FRACTION SECONDS [STEP] [INITIAL_RPM]`
//! (the load is ramped in over 4 s; INITIAL_RPM 0 starts from rest).

use chd622v20_engine::EngineModel;
use cuc_controller::ControllerModel;
use fmi_export::{Logger, Model};
use signals::{Causality, Interface, Values, VarType};

/// (from slot, to slot) pairs per type for the variables named alike with the given causalities.
fn connections(from: &Interface, from_causality: Causality, to: &Interface, to_causality: Causality) -> Vec<(VarType, usize, usize)> {
    from.variables
        .iter()
        .filter(|v| v.causality == from_causality)
        .filter_map(|v| {
            let w = to.by_name(&v.name)?;
            (w.causality == to_causality).then_some((v.var_type(), v.slot, w.slot))
        })
        .collect()
}

fn copy(links: &[(VarType, usize, usize)], from: &Values, to: &mut Values) {
    for &(t, a, b) in links {
        match t {
            VarType::Real => to.real[b] = from.real[a],
            VarType::Integer => to.integer[b] = from.integer[a],
            VarType::Boolean => to.boolean[b] = from.boolean[a],
        }
    }
}

fn main() {
    let args: Vec<f64> = std::env::args().skip(1).map(|a| a.parse().expect("number")).collect();
    let load_fraction = args.first().copied().unwrap_or(1.0);
    let seconds = args.get(1).copied().unwrap_or(20.0);
    let step = args.get(2).copied().unwrap_or(1e-3);
    let initial_rpm = args.get(3).copied().unwrap_or(1500.0);
    let rpm = std::f64::consts::PI / 30.0;
    let log = Logger::silent();
    let engine_interface = EngineModel::interface();
    let controller_interface = ControllerModel::interface();
    let to_engine = connections(controller_interface, Causality::Output, engine_interface, Causality::Input);
    let to_controller = connections(engine_interface, Causality::Output, controller_interface, Causality::Input);
    let mut ev = engine_interface.start_values();
    let mut cv = controller_interface.start_values();
    let ep = signals::engine::ports();
    let cp = signals::controller::ports();
    ev.set_real(ep.initial_speed, initial_rpm * rpm);
    cv.set_boolean(cp.start_request, true);
    let mut engine = EngineModel::instantiate(&ev);
    let mut controller = ControllerModel::instantiate(&cv);
    engine.initialize(&mut ev, 0.0, &log).unwrap();
    copy(&to_controller, &ev, &mut cv);
    controller.initialize(&mut cv, 0.0, &log).unwrap();
    let rated_torque = 22_920.0;
    let wall = std::time::Instant::now();
    let steps = (seconds / step).round() as u64;
    let mut next_print = 0.0;
    for n in 0..steps {
        let t = n as f64 * step;
        copy(&to_engine, &cv, &mut ev);
        ev.set_real(ep.load_torque, load_fraction * rated_torque * (t / 4.0).min(1.0));
        engine.do_step(&mut ev, t, step, &log).unwrap();
        copy(&to_controller, &ev, &mut cv);
        controller.do_step(&mut cv, t, step, &log).unwrap();
        let time = (n + 1) as f64 * step;
        if time >= next_print - 1e-9 {
            next_print += 0.5;
            let mean = |port| ev.reals(port).iter().sum::<f64>() / 20.0;
            let power = ev.real(ep.brake_power);
            let fuel_flow = ev.real(ep.fuel_mass_flow);
            println!(
                "t {time:6.2} rpm {:7.1} P {:5.0} kW imep {:5.1} pmax {:5.1} bar Tex {:4.0} C TC {:4.0} C boost {:4.2} bar rail {:5.0} bar pump {:4.2} main {:4.2} ms soi {:4.1} fuel {:4.0} mg bsfc {:4.0} lambda {:4.2} starter {}",
                ev.real(ep.engine_speed) / rpm,
                power / 1e3,
                mean(ep.imep) / 1e5,
                mean(ep.p_max) / 1e5,
                mean(ep.exhaust_gas_temperature) - 273.15,
                mean(ep.exhaust_temperature_sensor) - 273.15,
                ev.real(ep.boost_pressure) / 1e5,
                ev.real(ep.rail_pressure) / 1e5,
                cv.real(cp.rail_pump_command),
                cv.reals(cp.main_duration)[0] * 1e3,
                cv.reals(cp.main_soi)[0].to_degrees(),
                mean(ep.fuel_mass) * 1e6,
                fuel_flow * 3.6e6 / (power / 1e3).max(1.0),
                ev.real(ep.air_mass_flow) / (fuel_flow.max(1e-9) * 14.5),
                cv.boolean(cp.starter_on),
            );
        }
    }
    eprintln!("wall {:.3} s for {seconds} s simulated", wall.elapsed().as_secs_f64());
}

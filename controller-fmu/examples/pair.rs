//! The controller and the plant coupled in one process, without FMI, for calibration and quick
//! experiments: every controller output that is an engine input, and every engine output that
//! is a controller input, is copied at each communication point.
//!
//! `cargo run --release -p controller-fmu --example pair -- LOAD_FRACTION SECONDS [STEP] [INITIAL_RPM]`
//! (the load is ramped in over 4 s; INITIAL_RPM 0 starts from rest). Environment: STRATEGY
//! (default 1), DEAD=K@T (cylinder index K's injector dies at T s), FAULT=K@T@F (thermocouple
//! fault F on cylinder K from T s), STRETCH=K@F (cylinder K's main injection F times as long:
//! the compensation's own effect), DEV=K@D, UNIFORM, VARIATION, ACCEL, DUMP, PRINT.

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
    if std::env::var("UNIFORM").is_ok() {
        ev.reals_mut(ep.injector_deviation).fill(0.0);
    }
    if let Ok(d) = std::env::var("DEV") {
        // DEV=K@VALUE sets injector_deviation[K] (0-based)
        let (k, value) = d.split_once('@').expect("K@VALUE");
        ev.reals_mut(ep.injector_deviation)[k.parse::<usize>().expect("index")] = value.parse().expect("number");
    }
    if let Some(variation) = std::env::var("VARIATION").ok().and_then(|s| s.parse().ok()) {
        ev.set_real(ep.cyclic_variation, variation);
    }
    cv.set_boolean(cp.start_request, true);
    // SET=name=value,name=value overrides controller Real parameters by name
    if let Ok(list) = std::env::var("SET") {
        for item in list.split(',') {
            let (name, value) = item.split_once('=').expect("name=value");
            let variable = controller_interface.by_name(name).expect("a controller variable");
            cv.real[variable.slot] = value.parse().expect("number");
        }
    }
    // ESET=name=value,... overrides engine Real parameters by name (before initialization)
    if let Ok(list) = std::env::var("ESET") {
        for item in list.split(',') {
            let (name, value) = item.split_once('=').expect("name=value");
            let variable = engine_interface.by_name(name).expect("an engine variable");
            ev.real[variable.slot] = value.parse().expect("number");
        }
    }
    let strategy: i32 = std::env::var("STRATEGY").ok().and_then(|s| s.parse().ok()).unwrap_or(1);
    cv.integers_mut(cp.strategy)[0] = strategy;
    let event = |name: &str| -> Option<Vec<f64>> {
        std::env::var(name).ok().map(|s| s.split('@').map(|x| x.parse().expect("number")).collect())
    };
    let dead = event("DEAD");
    let fault = event("FAULT");
    let load_step = event("LOAD_STEP");
    let mut imep_sum = [0.0; 20];
    let mut fuel_sum = [0.0; 20];
    let mut fuel_count = 0.0;
    let mut imep_count = 0.0;
    let mut engine = EngineModel::instantiate(&ev);
    let mut controller = ControllerModel::instantiate(&cv);
    engine.initialize(&mut ev, 0.0, &log).unwrap();
    copy(&to_controller, &ev, &mut cv);
    controller.initialize(&mut cv, 0.0, &log).unwrap();
    let rated_torque = 22_920.0;
    // diagnostics switched by environment variables, read once
    let trace_speed = std::env::var("TRACE_SPEED").is_ok();
    let glitch = std::env::var("GLITCH").is_ok();
    let accel = std::env::var("ACCEL").is_ok();
    let stretch: Option<(usize, f64)> = std::env::var("STRETCH").ok().map(|s| {
        let (k, f) = s.split_once('@').expect("K@FACTOR");
        (k.parse().expect("index"), f.parse().expect("number"))
    });
    let wall = std::time::Instant::now();
    let steps = (seconds / step).round() as u64;
    let mut next_print = 0.0;
    // printed every PRINT s (default 0.5); CV of IMEP over each cylinder's mean since the last print
    let print_interval: f64 = std::env::var("PRINT").ok().and_then(|s| s.parse().ok()).unwrap_or(0.5);
    for n in 0..steps {
        let t = n as f64 * step;
        copy(&to_engine, &cv, &mut ev);
        if let Some((k, factor)) = stretch {
            // STRETCH=K@F: cylinder K's main injection lasts F times as long (an actuator test)
            ev.reals_mut(ep.main_duration)[k] *= factor;
        }
        ev.set_real(ep.load_torque, load_fraction * rated_torque * (t / 4.0).min(1.0));
        if let Some(l) = &load_step {
            // LOAD_STEP=FROM@TO@T: FROM (ramped in) until T, then TO at once (fractions of rated)
            let fraction = if t < l[2] { l[0] * (t / 4.0).min(1.0) } else { l[1] };
            ev.set_real(ep.load_torque, fraction * rated_torque);
        }
        if let Some(d) = &dead {
            if t >= d[1] {
                ev.reals_mut(ep.injector_deviation)[d[0] as usize] = -1.0;
            }
        }
        if let Some(f) = &fault {
            if t >= f[1] {
                ev.integers_mut(ep.thermocouple_fault)[f[0] as usize] = f[2] as i32;
            }
        }
        engine.do_step(&mut ev, t, step, &log).unwrap();
        copy(&to_controller, &ev, &mut cv);
        controller.do_step(&mut cv, t, step, &log).unwrap();
        let time = (n + 1) as f64 * step;
        if trace_speed && time > seconds - 0.01 {
            eprintln!("speed {:.2} {:.4}", ev.real(ep.crank_angle).to_degrees(), ev.real(ep.crank_speed));
        }
        if glitch && time > 6.0 {
            let imeps = ev.reals(ep.imep);
            let mean = imeps.iter().sum::<f64>() / 20.0;
            for k in 0..20 {
                if (imeps[k] / mean - 1.0).abs() > 0.1 && n % 10 == 0 {
                    eprintln!("glitch t {time:.4} cylinder {k} imep {:.2} bar mean {:.2} fuel {:.1} mg", imeps[k] / 1e5, mean / 1e5, ev.reals(ep.fuel_mass)[k] * 1e6);
                }
            }
        }
        for k in 0..20 {
            imep_sum[k] += ev.reals(ep.imep)[k];
            fuel_sum[k] += ev.reals(ep.fuel_mass)[k];
        }
        fuel_count += 1.0;
        imep_count += 1.0;
        if time >= next_print - 1e-9 {
            next_print += print_interval;
            if accel && time < seconds - 1e-9 {
                controller.take_acceleration_means();
            }
            let means: Vec<f64> = imep_sum.iter().map(|s| s / imep_count).collect();
            let m = means.iter().sum::<f64>() / 20.0;
            let cv_imep = (means.iter().map(|x| (x - m).powi(2)).sum::<f64>() / 20.0).sqrt() / m.abs().max(1.0);
            imep_sum = [0.0; 20];
            imep_count = 0.0;
            let ratios = cv.reals(cp.fuel_ratio);
            let status: Vec<String> = cv.integers(cp.cylinder_status).iter().map(|s| s.to_string()).collect();
            println!(
                "   cv_imep {:6.3} % speed_cv {:6.4} ratio {:5.3}..{:5.3} status {} alarm {} shutdown {}",
                cv_imep * 100.0,
                cv.real(cp.speed_cv),
                ratios.iter().cloned().fold(f64::INFINITY, f64::min),
                ratios.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
                status.join(""),
                cv.boolean(cp.alarm),
                cv.boolean(cp.shutdown),
            );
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
    if accel {
        // ACCEL: each cylinder's mean window acceleration over the last PRINT interval, in firing order
        let accelerations = controller.take_acceleration_means();
        let line: Vec<String> = signals::cylinders::FIRING_ORDER.iter().map(|&k| format!("{:.3}", accelerations[k].unwrap_or(f64::NAN))).collect();
        eprintln!("accel {}", line.join(" "));
    }
    if std::env::var("DUMP").is_ok() {
        for k in 0..20 {
            eprintln!(
                "{:>3} dev {:+.4} ratio {:.4} fuel {:6.1} mg imep {:5.2} bar T_ex {:6.1} K T_gas {:6.1} K",
                signals::cylinders::cylinder_name(k),
                ev.reals(ep.injector_deviation)[k],
                cv.reals(cp.fuel_ratio)[k],
                fuel_sum[k] / fuel_count * 1e6,
                imep_sum[k] / imep_count.max(1.0) / 1e5,
                ev.reals(ep.exhaust_temperature_sensor)[k],
                ev.reals(ep.exhaust_gas_temperature)[k],
            );
        }
    }
    eprintln!("wall {:.3} s for {seconds} s simulated", wall.elapsed().as_secs_f64());
}

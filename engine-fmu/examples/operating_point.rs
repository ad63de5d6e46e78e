//! Runs the plant at constant commands and prints the operating point, for calibration:
//! `cargo run --release -p engine-fmu --example operating_point -- LOAD_FRACTION MAIN_MS PUMP SECONDS`

use chd622v20_engine::plant::{Build, Commands, Plant, RATED_SPEED};
use signals::engine::DEFAULT_INJECTOR_DEVIATION;

fn main() {
    let args: Vec<f64> = std::env::args().skip(1).map(|a| a.parse().expect("number")).collect();
    let load = args.first().copied().unwrap_or(1.0) * 22_920.0;
    let main_ms = args.get(1).copied().unwrap_or(3.3);
    let pump = args.get(2).copied().unwrap_or(0.6);
    let seconds = args.get(3).copied().unwrap_or(5.0);
    let deg = std::f64::consts::PI / 180.0;
    let mut c = Commands {
        soi: [[20.0 * deg; 20], [6.0 * deg; 20], [-20.0 * deg; 20]],
        duration: [[0.25e-3; 20], [main_ms * 1e-3; 20], [0.0; 20]],
        starter_on: false,
        rail_pump_command: pump,
        load_torque: load,
        ambient_temperature: 298.15,
        coolant_temperature: 308.15,
        injector_deviation: DEFAULT_INJECTOR_DEVIATION,
        tdc_offset: [0.0; 20],
        thermocouple_fault: [0; 20],
        cyclic_variation: 0.0,
    };
    let mut plant = Plant::new(Build { rod_ratio: 0.25, inertia: 72.0 }, RATED_SPEED, 298.15, 1);
    let start = std::time::Instant::now();
    let mut t = 0.0;
    let mut integral = 0.0;
    let mut next_print = 0.0;
    while t < seconds {
        let dt = plant.step_size().min(1e-4);
        // a plain PI speed loop on the main pulse width holds 1500 r/min (calibration only)
        let error = (RATED_SPEED - plant.mean_speed) / RATED_SPEED;
        integral += error * dt;
        let main = (main_ms * 1e-3 * (1.0 + 3.0 * error + 2.0 * integral)).clamp(0.0, 4.5e-3);
        c.duration[1] = [main; 20];
        // load ramped in over 4 s so the turbochargers can follow (no smoke limiter here)
        c.load_torque = load * (t / 4.0).min(1.0);
        plant.advance(dt, &c);
        t += dt;
        if t >= next_print {
            next_print += 0.5;
            let r = &plant.results;
            let mean = |a: &[f64; 20]| a.iter().sum::<f64>() / 20.0;
            let fuel = mean(&r.fuel_mass);
            let power = plant.brake_torque * plant.mean_speed;
            let fuel_flow = fuel * 20.0 * plant.mean_speed / (4.0 * std::f64::consts::PI);
            let air: f64 = plant.compressor_flow.iter().sum();
            println!(
                "t {t:5.2} rpm {:6.1} Mb {:6.0} P {:6.0} kW imep {:5.1} pmax {:5.1} bar Tex {:5.0} C boost {:4.2} bar Ts {:4.0} C turbo {:6.0} rpm pem {:4.2} rail {:5.0} main {:4.2} ms fuel {:4.0} mg bsfc {:4.0} lambda {:4.2}",
                plant.mean_speed * 30.0 / std::f64::consts::PI,
                plant.brake_torque,
                power / 1e3,
                mean(&r.imep) / 1e5,
                mean(&r.p_max) / 1e5,
                mean(&r.exhaust_gas_temperature) - 273.15,
                plant.receiver.pressure() / 1e5,
                plant.boost_temperature - 273.15,
                plant.turbochargers[0].speed * 30.0 / std::f64::consts::PI,
                plant.manifolds[0].pressure() / 1e5,
                plant.rail.pressure / 1e5,
                c.duration[1][0] * 1e3,
                fuel * 1e6,
                fuel_flow * 3.6e6 / (power / 1e3).max(1.0),
                air / (fuel_flow.max(1e-9) * 14.5),
            );
        }
    }
    eprintln!("wall {:.3} s for {seconds} s simulated", start.elapsed().as_secs_f64());
}

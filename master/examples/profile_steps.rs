//! A short run for profilers (`valgrind --tool=callgrind`, perf): the packed FMUs through the
//! native master, settled at rated load with 1 ms steps, then `SECONDS` (default 0.5) at 1e-4 s
//! with the engine alone (`engine`, default) or the pair (`pair`), as `scripts/bench` measures.
//!
//! `cargo run --release -p cuc-master --example profile_steps -- [engine|pair] [SECONDS]`

use std::path::PathBuf;

use cuc_master::coupling::{Pair, Slave};

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let pair_mode = args.first().map(String::as_str) == Some("pair");
    let seconds: f64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(0.5);
    let dist = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../dist");
    let engine = Slave::load(&dist.join("CHD622V20_Engine.fmu"), "engine")?;
    let controller = Slave::load(&dist.join("CUC_Controller.fmu"), "controller")?;
    let mut pair = Pair::new(engine, controller, 1e-3);
    pair.initialize(&[], &[("start_request".into(), 1.0), ("strategy".into(), 1.0)])?;
    pair.engine.set("load_torque", 22_920.0)?;
    while pair.time() < 2.0 - 1e-9 {
        pair.step()?;
    }
    pair.set_step(1e-4);
    let steps = (seconds / 1e-4).round() as u64;
    let start = std::time::Instant::now();
    measured(&mut pair, steps, pair_mode)?;
    let wall = start.elapsed().as_secs_f64();
    eprintln!("{} steps of 1e-4 s: {:.2} µs per step, real-time factor {:.4}", steps, wall / steps as f64 * 1e6, wall / seconds);
    Ok(())
}

/// The measured steps (callgrind: `--collect-atstart=no --toggle-collect='*measured*'`).
#[inline(never)]
fn measured(pair: &mut Pair, steps: u64, pair_mode: bool) -> Result<(), String> {
    for _ in 0..steps {
        if pair_mode {
            pair.step()?;
        } else {
            pair.step_engine()?;
        }
    }
    Ok(())
}

"""Records strategy 1's ECU calibration of exhaust temperatures (controller-fmu/src/
exhaust_pattern_table.rs) on the calibration engines, as an engine builder would on the test bed:
engines of the type with their cylinders balanced (every per-cylinder error table at 0; the
position effects along the banks and the thermocouples' lag, radiation, conduction and noise every
engine of the type has left as they are; cyclic variation 1 %, seeds 5..8, which no benchmark
uses), at rated speed and four loads, open loop. The pattern is each cylinder's steady exhaust
temperature reading less the mean of the cylinders, averaged over the seeds: on a balanced engine
the readings still differ along the banks (the flywheel-end cylinders trap less air and run
hotter), which the loop must not read as fuel. The table is keyed by the governor's fuel demand
(`fuel_demand`).

    .venv/bin/python scripts/exhaust_calibration.py      (after scripts/build; under a minute)

then scripts/build again, so the controller carries the new table.
"""

import multiprocessing
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent

from cuc_cosim import Pair, Unpacked  # noqa: E402
from cuc_cosim.engines import per_cylinder  # noqa: E402
from cuc_cosim.rating import RATED_TORQUE  # noqa: E402

TABLES = ("injector_deviation", "injector_delay", "nozzle_coking", "port_flow_deviation", "tdc_offset",
          "thermocouple_bias", "pressure_sensor_gain", "pressure_sensor_offset")
BALANCED = {name: 0.0 for t in TABLES for name in per_cylinder(t, 0.0)} | {"cyclic_variation": 0.01}
LOADS = (0.25, 0.5, 0.75, 1.0)
SEEDS = (5, 6, 7, 8)
# the thermocouples settle within about 20 s of the load ramp; the pattern is read after that
SETTLED = 30.0
WINDOW = 10.0
OUTPUT = ROOT / "controller-fmu" / "src" / "exhaust_pattern_table.rs"
READINGS = [f"T_ex[{k}]" for k in range(1, 21)]


def calibrate(job):
    load, seed = job
    engine = Unpacked(str(ROOT / "dist" / "CHD622V20_Engine.fmu"))
    controller = Unpacked(str(ROOT / "dist" / "CUC_Controller.fmu"))
    pair = Pair(engine, controller, engine_values=BALANCED | {"seed": seed}, controller_values={"strategy": 0}, step=1e-3)
    pair.load = lambda t: load * RATED_TORQUE * min(t / 4.0, 1.0)
    try:
        pair.run(SETTLED)
        d = pair.run(WINDOW, record=READINGS + ["fuel_demand"], every=10)
    finally:
        pair.free()
        engine.cleanup()
        controller.cleanup()
    readings = np.array([d[n].mean() for n in READINGS])
    return load, float(np.mean(d["fuel_demand"])), readings - readings.mean()


def rust_array(values):
    return "[" + ", ".join(f"{v:.6e}" for v in values) + "]"


def write(rows):
    lines = [
        "//! Strategy 1's ECU calibration of exhaust temperatures, written by",
        "//! scripts/exhaust_calibration.py (do not edit): on balanced engines of the type (seeds 5..8),",
        "//! open loop at rated speed and four loads, each cylinder's steady exhaust temperature reading",
        "//! less the mean of the cylinders, K (A1..A10, B1..B10).",
        "//! FUEL: the governor's fuel demand per cylinder and cycle, kg.",
        "",
        "#[rustfmt::skip]",
        f"pub const FUEL: [f64; {len(rows)}] = {rust_array([r[0] for r in rows])};",
        "#[rustfmt::skip]",
        f"pub const PATTERN: [[f64; 20]; {len(rows)}] = [",
        *[f"    {rust_array(r[1])}," for r in rows],
        "];",
        "/// Spread of the pattern between the calibration engines (standard deviation per cylinder), K.",
        "#[rustfmt::skip]",
        f"pub const SPREAD: [[f64; 20]; {len(rows)}] = [",
        *[f"    {rust_array(r[2])}," for r in rows],
        "];",
    ]
    OUTPUT.write_text("\n".join(lines) + "\n")


def main():
    jobs = [(load, seed) for load in LOADS for seed in SEEDS]
    with multiprocessing.Pool(2) as pool:
        results = pool.map(calibrate, jobs)
    rows = []
    for load in LOADS:
        mine = [r for r in results if r[0] == load]
        patterns = np.array([r[2] for r in mine])
        rows.append((float(np.mean([r[1] for r in mine])), patterns.mean(axis=0), patterns.std(axis=0, ddof=1)))
        print(f"load {load:.2f}: pattern rms {patterns.mean(axis=0).std():.2f} K, "
              f"spread between engines {np.sqrt((patterns.std(axis=0, ddof=1) ** 2).mean()):.2f} K", file=sys.stderr)
    write(rows)
    print(f"wrote {OUTPUT.relative_to(ROOT)}", file=sys.stderr)


if __name__ == "__main__":
    main()

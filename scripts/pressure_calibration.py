"""Records the pressure loop's ECU calibration of trapped charge (controller-fmu/src/
charge_pattern_table.rs) on the calibration engines, as an engine builder would on the test bed:
engines of the type with their cylinders balanced and ideal pressure sensors (every per-cylinder
error table at 0; the position effects along the banks, the sensors' noise and the ring's tooth
errors every engine of the type has left as they are; cyclic variation 1 %, seeds 5..8, which no
benchmark uses), at rated speed and four loads, strategy 2 with the cut-out calibration and the
pattern off. Each engine's cut-outs give the rise of its motored compression per unit of boost
pressure, relative to the mean of the cylinders (the controller's `pressure_gain_estimate`):
with ideal sensors that is the engine type's own pattern of trapped pressure (the receiver's
pressure falling along the banks, the manifolds' pulses by firing order), which the loop must
not read as sensor gain. The table is the mean over the seeds, keyed by the governor's fuel
demand (`fuel_demand`) over the cut-outs.

    .venv/bin/python scripts/pressure_calibration.py      (after scripts/build; about a minute)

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
# the cut-outs run from the loop's release (about 14 s) one a second and more: done by 50 s
CALIBRATED_BY = 55.0
CUTS = (12.0, 50.0)
OUTPUT = ROOT / "controller-fmu" / "src" / "charge_pattern_table.rs"
GAINS = [f"pressure_gain_estimate[{k}]" for k in range(1, 21)]


def calibrate(job):
    load, seed = job
    engine = Unpacked(str(ROOT / "dist" / "CHD622V20_Engine.fmu"))
    controller = Unpacked(str(ROOT / "dist" / "CUC_Controller.fmu"))
    pair = Pair(engine, controller, engine_values=BALANCED | {"seed": seed},
                controller_values={"strategy": 2, "pressure_charge_pattern": False}, step=1e-3)
    pair.load = lambda t: load * RATED_TORQUE * min(t / 4.0, 1.0)
    try:
        pair.run(CUTS[0])
        d = pair.run(CUTS[1] - CUTS[0], record=["fuel_demand"], every=10)
        pair.run(CALIBRATED_BY - CUTS[1])
        pattern = np.array([pair.controller.get(n) for n in GAINS])
    finally:
        pair.free()
        engine.cleanup()
        controller.cleanup()
    if np.all(pattern == 1.0):
        raise RuntimeError(f"load {load}, seed {seed}: the cut-out calibration did not finish by {CALIBRATED_BY} s")
    return load, float(np.mean(d["fuel_demand"])), pattern / pattern.mean()


def rust_array(values):
    return "[" + ", ".join(f"{v:.6e}" for v in values) + "]"


def write(rows):
    lines = [
        "//! The pressure loop's ECU calibration of trapped charge, written by",
        "//! scripts/pressure_calibration.py (do not edit): on balanced engines of the type with ideal",
        "//! pressure sensors (seeds 5..8), at rated speed and four loads, each cylinder's motored rise",
        "//! per unit of boost pressure relative to the mean of the cylinders (A1..A10, B1..B10).",
        "//! FUEL: the governor's fuel demand per cylinder and cycle over the cut-outs, kg.",
        "",
        "#[rustfmt::skip]",
        f"pub const FUEL: [f64; {len(rows)}] = {rust_array([r[0] for r in rows])};",
        "#[rustfmt::skip]",
        f"pub const PATTERN: [[f64; 20]; {len(rows)}] = [",
        *[f"    {rust_array(r[1])}," for r in rows],
        "];",
        "/// Spread of the pattern between the calibration engines (standard deviation per cylinder).",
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
        print(f"load {load:.2f}: pattern rms {100 * patterns.mean(axis=0).std():.3f} %, "
              f"spread between engines {100 * np.sqrt((patterns.std(axis=0, ddof=1) ** 2).mean()):.3f} %", file=sys.stderr)
    write(rows)
    print(f"wrote {OUTPUT.relative_to(ROOT)}", file=sys.stderr)


if __name__ == "__main__":
    main()

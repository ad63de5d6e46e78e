"""What the ECU calibrations recorded on balanced engines share (scripts/exhaust_calibration.py,
scripts/pressure_calibration.py): the balanced engine of the type, the runs over loads and seeds
on two workers, the mean pattern per load with its spread between engines, and the Rust table
it is written as (FUEL, PATTERN, SPREAD; per cylinder A1..A10, B1..B10)."""

import contextlib
import multiprocessing

import numpy as np

from .coupling import Pair
from .engines import per_cylinder
from .rating import RATED_TORQUE
from .slave import Unpacked

TABLES = ("injector_deviation", "injector_delay", "nozzle_coking", "port_flow_deviation", "tdc_offset",
          "thermocouple_bias", "pressure_sensor_gain", "pressure_sensor_offset")
# every per-cylinder error at 0; the position effects, sensor imperfections and ring errors every
# engine of the type has keep the FMU's defaults
BALANCED = {name: 0.0 for t in TABLES for name in per_cylinder(t, 0.0)} | {"cyclic_variation": 0.01}
LOADS = (0.25, 0.5, 0.75, 1.0)
# seeds no benchmark uses
SEEDS = (5, 6, 7, 8)


@contextlib.contextmanager
def balanced_pair(dist, load, seed, controller_values):
    """The balanced engine of `seed` with the controller of `controller_values`, both from the
    folder `dist`, the load ramped to `load` of rated torque over 4 s; freed on leaving."""
    engine = Unpacked(str(dist / "CHD622V20_Engine.fmu"))
    controller = Unpacked(str(dist / "CUC_Controller.fmu"))
    pair = Pair(engine, controller, engine_values=BALANCED | {"seed": seed}, controller_values=controller_values, step=1e-3)
    pair.load = lambda t: load * RATED_TORQUE * min(t / 4.0, 1.0)
    try:
        yield pair
    finally:
        pair.free()
        engine.cleanup()
        controller.cleanup()


def patterns(run):
    """Runs `run((load, seed)) -> (load, fuel demand, pattern)` for every load and seed on two
    workers; returns per load (mean fuel demand, mean pattern, spread between the seeds)."""
    with multiprocessing.Pool(2) as pool:
        results = pool.map(run, [(load, seed) for load in LOADS for seed in SEEDS])
    rows = []
    for load in LOADS:
        mine = [r for r in results if r[0] == load]
        found = np.array([r[2] for r in mine])
        rows.append((load, float(np.mean([r[1] for r in mine])), found.mean(axis=0), found.std(axis=0, ddof=1)))
    return rows


def rust_array(values):
    return "[" + ", ".join(f"{v:.6e}" for v in values) + "]"


def write_table(path, header, rows, spread_unit=""):
    """The Rust table of `rows` (from `patterns`), after the module comment `header` (lines)."""
    lines = [
        *[f"//! {line}" for line in header],
        "//! FUEL: the governor's fuel demand per cylinder and cycle over the runs, kg.",
        "",
        "#[rustfmt::skip]",
        f"pub const FUEL: [f64; {len(rows)}] = {rust_array([r[1] for r in rows])};",
        "#[rustfmt::skip]",
        f"pub const PATTERN: [[f64; 20]; {len(rows)}] = [",
        *[f"    {rust_array(r[2])}," for r in rows],
        "];",
        f"/// Spread of the pattern between the calibration engines (standard deviation per cylinder){spread_unit}.",
        "#[rustfmt::skip]",
        f"pub const SPREAD: [[f64; 20]; {len(rows)}] = [",
        *[f"    {rust_array(r[3])}," for r in rows],
        "];",
    ]
    path.write_text("\n".join(lines) + "\n")

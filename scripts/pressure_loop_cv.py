"""The pressure loop (strategy 2) against open loop (strategy 0) on engines with one kind of
per-cylinder error drawn from seeds 1..3 (not the benchmark's 2112..): CV across the cylinders
of each cylinder's mean truth IMEP and the standard deviation of their mean CA50 over the last
10 s of a 90 s run (1 ms step, load ramped in over 4 s). Every other parameter is the FMU's
default (cyclic variation 1 %, the common sensor imperfections), the per-cylinder tables zeroed.

    .venv/bin/python scripts/pressure_loop_cv.py [--kinds tdc,sensor,flow,as-built]
        [--loads 0.25,1.0] [--seeds 1,2,3] [--strategies 0,2] [--step 1e-3] [--time 90]
        [--set CONTROLLER_PARAMETER=VALUE ...]

Prints one CSV line per run: kind,seed,load,strategy,cv_imep,sd_ca50_deg.
"""

import argparse
import math
import pathlib

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent

from cuc_cosim import Pair, Unpacked, metrics  # noqa: E402
from cuc_cosim.engines import per_cylinder  # noqa: E402
from cuc_cosim.rating import RATED_TORQUE  # noqa: E402

DEG = math.pi / 180.0
ZEROED = ("injector_deviation", "injector_delay", "nozzle_coking", "port_flow_deviation", "tdc_offset",
          "thermocouple_bias", "pressure_sensor_gain", "pressure_sensor_offset")


def table(name, values):
    return {f"{name}[{k + 1}]": float(v) for k, v in enumerate(values)}


def engine_values(kind, seed):
    rng = np.random.default_rng(seed)
    values = {}
    for name in ZEROED:
        values.update(per_cylinder(name, 0.0))
    tdc = sensor = flow = kind == "as-built"
    tdc |= kind == "tdc"
    sensor |= kind == "sensor"
    flow |= kind == "flow"
    if tdc:
        values.update(table("tdc_offset", rng.normal(0.0, 0.3 * DEG, 20)))
    if sensor:
        values.update(table("pressure_sensor_gain", rng.normal(0.0, 0.02, 20)))
        values.update(table("pressure_sensor_offset", rng.normal(0.0, 0.3e5, 20)))
    if flow:
        values.update(table("injector_deviation", rng.normal(0.0, 0.03, 20)))
    if kind == "as-built":
        values.update(table("injector_delay", rng.normal(0.0, 15e-6, 20)))
        coking = np.zeros(20)
        coking[rng.choice(20, 4, replace=False)] = 0.08
        values.update(table("nozzle_coking", coking))
        values.update(table("thermocouple_bias", rng.normal(0.0, 8.0, 20)))
        values.update(table("port_flow_deviation", rng.normal(0.0, 0.02, 20)))
    return values


def measure(engine, controller, values, load, strategy, step, seconds, settings=None):
    controller_values = {"strategy": strategy, **(settings or {})}
    pair = Pair(engine, controller, engine_values=values, controller_values=controller_values, step=step)
    pair.load = lambda t: load * RATED_TORQUE * min(t / 4.0, 1.0)
    imep = [f"imep[{k}]" for k in range(1, 21)]
    ca50 = [f"ca50[{k}]" for k in range(1, 21)]
    every = max(1, int(round(5e-3 / step)))
    try:
        pair.run(seconds - 10.0)
        d = pair.run(10.0, record=imep + ca50, every=every)
    finally:
        pair.free()
    phasing = [d[c].mean() / DEG for c in ca50]
    return metrics.cv([d[c].mean() for c in imep]), float(np.std(phasing))


def main():
    a = argparse.ArgumentParser()
    a.add_argument("--kinds", default="tdc,sensor,flow,as-built")
    a.add_argument("--loads", default="0.25,1.0")
    a.add_argument("--seeds", default="1,2,3")
    a.add_argument("--strategies", default="0,2")
    a.add_argument("--step", type=float, default=1e-3)
    a.add_argument("--time", type=float, default=90.0)
    a.add_argument("--set", action="append", default=[], help="controller parameter NAME=VALUE")
    args = a.parse_args()
    settings = {n: int(v) if v.lstrip("-").isdigit() else float(v) for n, v in (x.split("=") for x in args.set)}
    engine = Unpacked(str(ROOT / "dist" / "CHD622V20_Engine.fmu"))
    controller = Unpacked(str(ROOT / "dist" / "CUC_Controller.fmu"))
    print("kind,seed,load,strategy,cv_imep,sd_ca50_deg", flush=True)
    try:
        for kind in args.kinds.split(","):
            for seed in [int(s) for s in args.seeds.split(",")]:
                values = engine_values(kind, seed)
                for load in [float(x) for x in args.loads.split(",")]:
                    for strategy in [int(s) for s in args.strategies.split(",")]:
                        cv, sd = measure(engine, controller, values, load, strategy, args.step, args.time, settings)
                        print(f"{kind},{seed},{load},{strategy},{cv:.5f},{sd:.4f}", flush=True)
    finally:
        engine.cleanup()
        controller.cleanup()


if __name__ == "__main__":
    main()

"""Records the speed stage's ECU calibration (controller-fmu/src/speed_signature_table.rs) on a
calibration engine, as an engine builder would on the test bed: an engine of the type with its
cylinders balanced (every per-cylinder error table at 0, the sensor imperfections and position
effects every engine of the type has left as they are, cyclic variation 1 %, seed 5, which no
benchmark uses), at rated speed and four loads, open loop. At each load:

- the balanced engine's own half orders y0 (the controller's `speed_order[i]` over one analysis
  interval), over six runs of different seeds, and their spread from run to run (which is
  larger than an interval's block noise: the resonant half orders follow the governor's slow
  wander of the speed);
- the signatures: forty runs with one cylinder's injector 4 % rich or lean, twenty with one
  cylinder's TDC 0.5° late, twenty with one cylinder's valve flow 4 % high; each cylinder's work
  from the bed's indication (the plant's `imep[k]`) relative to the balanced mean; by least
  squares over the eighty, y − y0 = A·work + B·shift + C·charge: A the response to work, B and
  C to a TDC shift (rad) and a valve-flow error at equal work (y0 stays the balanced runs' mean:
  the response is not quite linear, and an intercept fitted through the perturbed runs misses
  the balanced engine by several of its spreads).

- the signature's error on whole patterns: six engines with a random flow pattern (σ 3 %, one per
  seed), each one's half orders against y0 + A·work.

The table is keyed by the governor's fuel demand (`fuel_demand`), which the ECU knows.

    .venv/bin/python scripts/speed_calibration.py      (after scripts/build; about 15 minutes)

then scripts/build again, so the controller carries the new table.
"""

import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent

from cuc_cosim import Pair, Unpacked  # noqa: E402
from cuc_cosim import calibration  # noqa: E402
from cuc_cosim.calibration import LOADS, rust_array  # noqa: E402
from cuc_cosim.rating import RATED_TORQUE  # noqa: E402

BALANCED = calibration.BALANCED | {"seed": 5}
SEEDS = (5, 6, 7, 8, 9, 10)
# the perturbations: a cylinder's work through its injector (4 % rich and lean), its TDC (0.5°)
# and its charge through its valve flow (4 %); the last two are what other error kinds do to the
# speed without the work the loop can correct, which the estimator must tell apart
FAMILIES = {
    "work": ("injector_deviation", (0.04, -0.04)),
    "shift": ("tdc_offset", (np.radians(0.5),)),
    "charge": ("port_flow_deviation", (0.04,)),
}
# the validation engines' injector spread (the size of an as-built engine's flow errors)
VALIDATION_SPREAD = 0.03
COMPONENTS = 10
CYLINDERS = range(1, 21)
# the controller's analysis intervals close every compensation_interval (8 s) of steady running
# from exhaust_valid_delay (10 s): at 18, 26 and 34 s; the one recorded is 26..34 s
INTERVAL = (26.0, 34.0)
OUTPUT = ROOT / "controller-fmu" / "src" / "speed_signature_table.rs"


def run(engine, controller, load, values):
    pair = Pair(engine, controller, engine_values=values, controller_values={"strategy": 0}, step=1e-3)
    pair.load = lambda t: load * RATED_TORQUE * min(t / 4.0, 1.0)
    try:
        pair.run(INTERVAL[0])
        d = pair.run(INTERVAL[1] - INTERVAL[0] + 0.005, record=[f"imep[{k}]" for k in CYLINDERS] + ["engine_speed"], every=10)
        orders = np.array([pair.controller.get(f"speed_order[{i}]") for i in range(1, COMPONENTS + 1)])
        errors = np.array([pair.controller.get(f"speed_order_error[{i}]") for i in range(1, COMPONENTS + 1)])
        fuel = pair.controller.get("fuel_demand")
    finally:
        pair.free()
    imep = np.array([d[f"imep[{k}]"].mean() for k in CYLINDERS])
    return orders, errors, fuel, imep, d["engine_speed"].mean()


def calibrate(engine, controller, load):
    balanced = [run(engine, controller, load, {**BALANCED, "seed": seed}) for seed in SEEDS]
    imep0 = np.mean([b[3] for b in balanced], axis=0)
    y0 = np.mean([b[0] for b in balanced], axis=0)
    rows, regressors = [], []
    for family, (parameter, deviations) in FAMILIES.items():
        for k in CYLINDERS:
            for deviation in deviations:
                y, _, _, imep, _ = run(engine, controller, load, {**BALANCED, f"{parameter}[{k}]": deviation})
                work = (imep - imep0) / imep0.mean()
                known = np.zeros((len(FAMILIES) - 1, len(CYLINDERS)))
                if family != "work":
                    known[list(FAMILIES).index(family) - 1, k - 1] = deviation
                rows.append(y - y0)
                regressors.append(np.concatenate([work - work.mean(), known.ravel()]))
    y, x = np.array(rows).T, np.array(regressors).T
    # y − y0 = A·work + B·shift + C·charge, least squares over every run
    solution = y @ np.linalg.pinv(x)
    signature, nuisance = solution[:, :20], solution[:, 20:]
    spread = np.std([b[0] for b in balanced], axis=0, ddof=1)
    residual = y - solution @ x
    fuel = float(np.mean([b[2] for b in balanced]))
    speed = float(np.mean([b[4] for b in balanced]))
    singular = " ".join(f"{v:.1e}" for v in np.linalg.svd(signature, compute_uv=False))
    print(f"load {load:.0%}: fuel {fuel * 1e6:.1f} mg, speed {speed:.2f} rad/s, |y0| {np.linalg.norm(y0):.2e}, "
          f"run-to-run spread {np.array2string(spread, formatter={'float': '{:.1e}'.format})}, singular values "
          f"{singular}, fit residual {np.sqrt(np.mean(residual ** 2)):.1e}", file=sys.stderr, flush=True)
    # how strongly the runs moved each cylinder's work: A's error per entry is the spread over
    # its square root, which the stage adds to its noise
    design = float(np.mean(np.sum(x[:20] ** 2, axis=1)))
    error = validate(engine, controller, load, y0, signature, spread)
    return fuel, y0, spread, signature, speed, nuisance[:, :20], nuisance[:, 20:], design, error


def validate(engine, controller, load, y0, signature, spread):
    """How well the signature predicts the half orders of engines whose every injector is off
    (the balanced engine with a random flow pattern, σ `VALIDATION_SPREAD`, one per seed): the
    variance of y − y0 − A·work beyond the balanced runs' spread, per unit |work|², pooled over
    each order's cosine and sine part. The signature is recorded one cylinder at a time; a whole
    pattern moves the shaft by more than the sum of its cylinders' signatures."""
    misses, sizes = [], []
    for seed in SEEDS:
        rng = np.random.default_rng(seed)
        pattern = {f"injector_deviation[{k}]": float(d) for k, d in zip(CYLINDERS, rng.normal(0.0, VALIDATION_SPREAD, 20))}
        y, _, _, imep, _ = run(engine, controller, load, {**BALANCED, "seed": seed, **pattern})
        work = imep / imep.mean() - 1.0
        misses.append((y - y0 - signature @ work) ** 2 - spread ** 2)
        sizes.append(float(work @ work))
    per_component = np.mean(misses, axis=0) / np.mean(sizes)
    pooled = np.repeat(0.5 * (per_component[0::2] + per_component[1::2]), 2)
    error = np.maximum(pooled, 0.0)
    print(f"load {load:.0%}: signature error (rms per unit |work|) "
          f"{np.array2string(np.sqrt(error), formatter={'float': '{:.1e}'.format})}", file=sys.stderr, flush=True)
    return error


def write(rows, speed):
    lines = [
        "//! The speed stage's ECU calibration, written by scripts/speed_calibration.py (do not edit):",
        "//! recorded on the balanced calibration engine at rated speed, open loop, at four loads.",
        "//! FUEL: the governor's fuel demand per cylinder and cycle, kg; BALANCED: that engine's",
        "//! half-order components (`speed_order`), BALANCED_ERROR their spread from run to run; SIGNATURE:",
        "//! each component's response to one cylinder's relative work (rows: components, columns:",
        "//! cylinders A1..A10, B1..B10), SIGNATURE_DESIGN how strongly the runs moved each cylinder's",
        "//! work, SIGNATURE_ERROR its error on whole patterns; SHIFT_SIGNATURE to its TDC shift (per rad)",
        "//! and CHARGE_SIGNATURE to its valve-flow error (per unit), each at equal work.",
        "",
        "/// Mean engine speed of the calibration, rad/s.",
        f"pub const CALIBRATION_SPEED: f64 = {speed:.4f};",
        "#[rustfmt::skip]",
        f"pub const FUEL: [f64; {len(rows)}] = {rust_array([r[0] for r in rows])};",
        "/// Σ over the runs of a cylinder's relative work change squared (the mean over cylinders).",
        "#[rustfmt::skip]",
        f"pub const SIGNATURE_DESIGN: [f64; {len(rows)}] = {rust_array([r[7] for r in rows])};",
        "#[rustfmt::skip]",
        f"pub const BALANCED: [[f64; 10]; {len(rows)}] = [",
        *[f"    {rust_array(r[1])}," for r in rows],
        "];",
        "#[rustfmt::skip]",
        f"pub const BALANCED_ERROR: [[f64; 10]; {len(rows)}] = [",
        *[f"    {rust_array(r[2])}," for r in rows],
        "];",
        "/// The signature's error on whole patterns (engines with every injector off): variance of each",
        "/// component per unit |work|² beyond the balanced spread.",
        "#[rustfmt::skip]",
        f"pub const SIGNATURE_ERROR: [[f64; 10]; {len(rows)}] = [",
        *[f"    {rust_array(r[8])}," for r in rows],
        "];",
    ]
    for name, column in (("SIGNATURE", 3), ("SHIFT_SIGNATURE", 5), ("CHARGE_SIGNATURE", 6)):
        lines += ["#[rustfmt::skip]", f"pub const {name}: [[[f64; 20]; 10]; {len(rows)}] = ["]
        for r in rows:
            lines.append("    [")
            lines += [f"        {rust_array(row)}," for row in r[column]]
            lines.append("    ],")
        lines.append("];")
    OUTPUT.write_text("\n".join(lines) + "\n")


def main():
    engine = Unpacked(str(ROOT / "dist" / "CHD622V20_Engine.fmu"))
    controller = Unpacked(str(ROOT / "dist" / "CUC_Controller.fmu"))
    try:
        rows = [calibrate(engine, controller, load) for load in LOADS]
    finally:
        engine.cleanup()
        controller.cleanup()
    write(rows, float(np.mean([r[4] for r in rows])))
    print(f"wrote {OUTPUT.relative_to(ROOT)}", file=sys.stderr)


if __name__ == "__main__":
    main()

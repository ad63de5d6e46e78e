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

import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent

from cuc_cosim.calibration import balanced_pair, patterns, write_table  # noqa: E402

# the cut-outs run from the loop's release (about 14 s) one a second and more: done by 50 s
CALIBRATED_BY = 55.0
CUTS = (12.0, 50.0)
OUTPUT = ROOT / "controller-fmu" / "src" / "charge_pattern_table.rs"
GAINS = [f"pressure_gain_estimate[{k}]" for k in range(1, 21)]
HEADER = [
    "The pressure loop's ECU calibration of trapped charge, written by",
    "scripts/pressure_calibration.py (do not edit): on balanced engines of the type with ideal",
    "pressure sensors (seeds 5..8), at rated speed and four loads, each cylinder's motored rise",
    "per unit of boost pressure relative to the mean of the cylinders (A1..A10, B1..B10).",
]


def calibrate(job):
    load, seed = job
    with balanced_pair(ROOT / "dist", load, seed, {"strategy": 2, "pressure_charge_pattern": False}) as pair:
        pair.run(CUTS[0])
        d = pair.run(CUTS[1] - CUTS[0], record=["fuel_demand"], every=10)
        pair.run(CALIBRATED_BY - CUTS[1])
        pattern = np.array([pair.controller.get(n) for n in GAINS])
    if np.all(pattern == 1.0):
        raise RuntimeError(f"load {load}, seed {seed}: the cut-out calibration did not finish by {CALIBRATED_BY} s")
    return load, float(np.mean(d["fuel_demand"])), pattern / pattern.mean()


def main():
    rows = patterns(calibrate)
    for load, _, pattern, spread in rows:
        print(f"load {load:.2f}: pattern rms {100 * pattern.std():.3f} %, "
              f"spread between engines {100 * np.sqrt((spread ** 2).mean()):.3f} %", file=sys.stderr)
    write_table(OUTPUT, HEADER, rows)
    print(f"wrote {OUTPUT.relative_to(ROOT)}", file=sys.stderr)


if __name__ == "__main__":
    main()

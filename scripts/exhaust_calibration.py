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

import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent

from cuc_cosim.calibration import balanced_pair, patterns, write_table  # noqa: E402

# the thermocouples settle within about 20 s of the load ramp; the pattern is read after that
SETTLED = 30.0
WINDOW = 10.0
OUTPUT = ROOT / "controller-fmu" / "src" / "exhaust_pattern_table.rs"
READINGS = [f"T_ex[{k}]" for k in range(1, 21)]
HEADER = [
    "Strategy 1's ECU calibration of exhaust temperatures, written by",
    "scripts/exhaust_calibration.py (do not edit): on balanced engines of the type (seeds 5..8),",
    "open loop at rated speed and four loads, each cylinder's steady exhaust temperature reading",
    "less the mean of the cylinders, K (A1..A10, B1..B10).",
]


def calibrate(job):
    load, seed = job
    with balanced_pair(ROOT / "dist", load, seed, {"strategy": 0}) as pair:
        pair.run(SETTLED)
        d = pair.run(WINDOW, record=READINGS + ["fuel_demand"], every=10)
    readings = np.array([d[n].mean() for n in READINGS])
    return load, float(np.mean(d["fuel_demand"])), readings - readings.mean()


def main():
    rows = patterns(calibrate)
    for load, _, pattern, spread in rows:
        print(f"load {load:.2f}: pattern rms {pattern.std():.2f} K, "
              f"spread between engines {np.sqrt((spread ** 2).mean()):.2f} K", file=sys.stderr)
    write_table(OUTPUT, HEADER, rows, ", K")
    print(f"wrote {OUTPUT.relative_to(ROOT)}", file=sys.stderr)


if __name__ == "__main__":
    main()

"""Interleaved comparison of two builds' FMUs with the native benchmark (never a pass/fail test).

    python3 scripts/bench_compare.py ROUNDS DIST_A DIST_B

Runs `target/release/bench DIST 1` on the two directories of packed FMUs in turn, ROUNDS times
(A first in even rounds, B first in odd ones), and prints for the engine, the native pair and
idle the median and lowest of each and the median of the paired ratios B/A. This machine's
speed swings by up to 2x within minutes, so single runs of two builds tell little; runs side by
side see the same spell. Keep a build's FMUs with `cp dist/*.fmu DIR/` before rebuilding, and
build the `bench` binary first (`scripts/build`)."""

import json
import pathlib
import statistics
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
KEYS = ["engine_rtf", "pair_native_rtf", "engine_rtf_idle"]


def run(dist):
    out = subprocess.run([str(ROOT / "target" / "release" / "bench"), dist, "1"], capture_output=True, text=True, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main():
    rounds, a, b = int(sys.argv[1]), sys.argv[2], sys.argv[3]
    figures = {side: {k: [] for k in KEYS} for side in "AB"}
    ratios = {k: [] for k in KEYS}
    for i in range(rounds):
        if i % 2:
            y, x = run(b), run(a)
        else:
            x, y = run(a), run(b)
        for k in KEYS:
            figures["A"][k].append(x[k])
            figures["B"][k].append(y[k])
            ratios[k].append(y[k] / x[k])
    for k in KEYS:
        fa, fb = figures["A"][k], figures["B"][k]
        print(
            f"{k}: A median {statistics.median(fa):.4f} lowest {min(fa):.4f} | "
            f"B median {statistics.median(fb):.4f} lowest {min(fb):.4f} | B/A paired median {statistics.median(ratios[k]):.3f}"
        )


if __name__ == "__main__":
    main()

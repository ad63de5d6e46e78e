"""Runs the demo's scenario files on the pair with the native master (`cuc-master`, default) or
through fmpy (`python -m cuc_cosim`, the same scenarios and the same trajectories), several
at a time, and reads the recorded CSV back."""

import concurrent.futures
import csv
import json
import os
import pathlib
import subprocess
import sys

from cuc_cosim import RATED_TORQUE

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "out"
MASTERS = {
    "native": [str(ROOT / "target" / "release" / "cuc-master")],
    "fmpy": [sys.executable, "-m", "cuc_cosim"],
}


def run(scenario, name, master="native"):
    """Writes `scenario` (a dict) as out/NAME.json with its output out/NAME.csv, runs it and
    returns the recording as {column: [values]}."""
    OUT.mkdir(exist_ok=True)
    scenario = dict(scenario, record=dict(scenario["record"], output=str(OUT / f"{name}.csv")))
    path = OUT / f"{name}.json"
    path.write_text(json.dumps(scenario, indent=1))
    done = subprocess.run(MASTERS[master] + [str(path)], capture_output=True, text=True, cwd=ROOT)
    if done.returncode != 0:
        raise RuntimeError(f"{name}: {done.stderr.strip().splitlines()[-1] if done.stderr.strip() else 'failed'}")
    return read(OUT / f"{name}.csv")


def run_all(jobs, master="native"):
    """Runs [(scenario, name)] in parallel, one per core; returns {name: recording}."""
    workers = max(1, min(len(jobs), os.cpu_count() or 1))
    with concurrent.futures.ThreadPoolExecutor(workers) as pool:
        futures = {name: pool.submit(run, scenario, name, master) for scenario, name in jobs}
        return {name: f.result() for name, f in futures.items()}


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}

"""The native master (`cuc-master`, fmi crate) and the fmpy master (`tests/pair.py`) take the
same steps in the same order (Jacobi, inputs set before each step), so on one scenario they
give the same trajectory to the last bit."""

import csv
import json
import pathlib
import subprocess

import numpy as np

from pair import Pair

ROOT = pathlib.Path(__file__).resolve().parent.parent
RECORD = ["engine_speed", "boost_pressure", "rail_pressure", "imep[1]", "T_ex[5]", "main_duration[3]"]


def load(t):
    return 11_460.0 * min(t / 2.0, 1.0)


def test_native_and_fmpy_masters_agree_exactly(engine, controller, tmp_path):
    scenario = {
        "engine": str(ROOT / "dist" / "CHD622V20_Engine.fmu"),
        "controller": str(ROOT / "dist" / "CUC_Controller.fmu"),
        "stop_time": 3.0,
        "step": 0.001,
        "profiles": {"start_request": [[0, 1]], "load_torque": [[0, 0], [2, 11460], [3, 11460]]},
        "record": {"every": 0.1, "variables": RECORD, "output": str(tmp_path / "native.csv")},
    }
    path = tmp_path / "scenario.json"
    path.write_text(json.dumps(scenario))
    subprocess.run([str(ROOT / "target" / "release" / "cuc-master"), str(path)], check=True, capture_output=True)
    with open(tmp_path / "native.csv") as f:
        native = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)][1:]

    pair = Pair(engine, controller, step=1e-3)
    pair.load = load
    try:
        fmpy = pair.run(3.0, record=RECORD, every=100)
    finally:
        pair.free()
    assert len(native) == len(fmpy["time"]) == 30
    for i, row in enumerate(native):
        assert abs(row["time"] - fmpy["time"][i]) < 1e-9
        for name in RECORD:
            assert row[name] == fmpy[name][i], (row["time"], name, row[name], fmpy[name][i])
    assert np.isfinite(fmpy["engine_speed"]).all()

"""The paper's comparison (Figure 21): for 25, 50, 75 and 100 % load and strategies 0, 1, 2, the
cross-cylinder CV of IMEP, p_max and exhaust temperature, each cylinder averaged over the last
10 s of a warm-start run at rated speed (90 s, of which the pressure loop's cut-out calibration
takes the first 45 s; 75 s with the demo's --quick). Written as OUT/cv_table.csv (load in percent, CV as a fraction) and printed. The runs use the
flow-spread-only engine (cuc_cosim.engines), the engine these comparisons are made on; how the
controller does on the as-built default: docs/as-built-engine.md."""

import csv

from .. import metrics
from ..engines import FLOW_SPREAD_ONLY
from ..rating import RATED_TORQUE

GROUPS = {"imep": "imep", "pmax": "p_max", "tex": "T_ex"}
LOADS = (0.25, 0.5, 0.75, 1.0)
STRATEGIES = (0, 1, 2)
AVERAGED = 10.0  # seconds at the end of each run


def name(load, strategy):
    return f"cv_{int(load * 100)}_{strategy}"


def scenario(load, strategy, seconds):
    return {
        "stop_time": seconds,
        "step": 0.001,
        "engine_parameters": FLOW_SPREAD_ONLY,
        "controller_parameters": {"strategy": strategy},
        "profiles": {"start_request": [[0, 1]], "load_torque": [[0, 0], [4, load * RATED_TORQUE]]},
        "record": {"every": 0.05, "variables": [f"{v}[{k}]" for v in GROUPS.values() for k in metrics.CYLINDERS], "output": ""},
    }


def jobs(seconds):
    """[(scenario, name)] of every load and strategy."""
    return [(scenario(load, s, seconds), name(load, s)) for load in LOADS for s in STRATEGIES]


def table_from(recordings, seconds):
    """The rows of cv_table.csv and each run's cylinder means {(load %, strategy): {key: [20]}}."""
    rows, means = [], {}
    for load in LOADS:
        for s in STRATEGIES:
            recording = recordings[name(load, s)]
            averaged = metrics.rows_after(recording["time"], seconds - AVERAGED)
            m = {key: metrics.cylinder_means(recording, group, averaged) for key, group in GROUPS.items()}
            means[(int(load * 100), s)] = m
            rows.append({"load": int(load * 100), "strategy": s, **{f"cv_{k}": metrics.cv(v) for k, v in m.items()}})
    return rows, means


def write(rows, path):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=["load", "strategy", "cv_imep", "cv_pmax", "cv_tex"])
        writer.writeheader()
        writer.writerows(rows)
    print("load %  strategy  CV IMEP   CV p_max  CV T_ex")
    for row in rows:
        print(f"{row['load']:6d}  {row['strategy']:8d}  {row['cv_imep']:7.3%}  {row['cv_pmax']:7.3%}  {row['cv_tex']:7.3%}")
    print(f"wrote {path}")

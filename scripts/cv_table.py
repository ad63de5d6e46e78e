"""The paper's comparison (Figure 21): for 25, 50, 75 and 100 % load and strategies 0, 1, 2, the
cross-cylinder CV of IMEP, p_max and exhaust temperature, each cylinder averaged over the last
10 s of a 60 s warm-start run at 1500 r/min, through the native master `cuc-master`. Writes
out/cv_table.csv (load in percent, CV as a fraction) and prints it. `--quick` runs 30 s."""

import csv
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "out"
RATED_TORQUE = 22_920.0
CYLINDERS = range(1, 21)
GROUPS = {"imep": "imep", "pmax": "p_max", "tex": "T_ex"}


def run(load, strategy, seconds):
    name = f"cv_{int(load * 100)}_{strategy}"
    scenario = {
        "stop_time": seconds,
        "step": 0.001,
        "controller_parameters": {"strategy": strategy},
        "profiles": {"start_request": [[0, 1]], "load_torque": [[0, 0], [4, load * RATED_TORQUE]]},
        "record": {
            "every": 0.05,
            "variables": [f"{v}[{k}]" for v in GROUPS.values() for k in CYLINDERS],
            "output": str(OUT / f"{name}.csv"),
        },
    }
    path = OUT / f"{name}.json"
    path.write_text(json.dumps(scenario))
    subprocess.run([str(ROOT / "target/release/cuc-master"), str(path)], check=True, capture_output=True, cwd=ROOT)
    with open(OUT / f"{name}.csv") as f:
        rows = [r for r in csv.DictReader(f) if float(r["time"]) > seconds - 10.0]
    result = {}
    for key, variable in GROUPS.items():
        means = [sum(float(r[f"{variable}[{k}]"]) for r in rows) / len(rows) for k in CYLINDERS]
        mean = sum(means) / len(means)
        sd = (sum((m - mean) ** 2 for m in means) / len(means)) ** 0.5
        result[key] = sd / mean
    return result


def main():
    seconds = 30.0 if "--quick" in sys.argv else 60.0
    OUT.mkdir(exist_ok=True)
    table = []
    for load in (0.25, 0.5, 0.75, 1.0):
        for strategy in (0, 1, 2):
            cv = run(load, strategy, seconds)
            table.append({"load": int(load * 100), "strategy": strategy, **{f"cv_{k}": v for k, v in cv.items()}})
    with open(OUT / "cv_table.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=["load", "strategy", "cv_imep", "cv_pmax", "cv_tex"])
        writer.writeheader()
        writer.writerows(table)
    print("load %  strategy  CV IMEP   CV p_max  CV T_ex")
    for row in table:
        print(f"{row['load']:6d}  {row['strategy']:8d}  {row['cv_imep']:7.3%}  {row['cv_pmax']:7.3%}  {row['cv_tex']:7.3%}")
    print(f"wrote {(OUT / 'cv_table.csv').relative_to(ROOT)}")


if __name__ == "__main__":
    main()

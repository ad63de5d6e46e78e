"""The main job (`scripts/demo`): the paper's experiments on the pair, through the native master
(default) or fmpy (`--fmpy`): start and idle (Figure 19a), load steps at rated speed (19b), a
dead injector under the exhaust-temperature strategy, and the strategy comparison at four loads
(Figures 20 and 21). Prints what a classification society would ask for and the CV table, and
writes the figures, out/cv_table.csv and out/report.md. `--quick` runs the comparison for 30 s
instead of 60 s."""

import datetime
import json
import pathlib
import subprocess
import sys

import cv_table
import demo_figures
from experiments import OUT, ROOT, run_all

RPM = demo_figures.RPM
SCENARIOS = ROOT / "master" / "scenarios"
# the load steps of master/scenarios/load_steps.json: (time, label)
LOAD_STEPS = ((12.0, "0 → 50 %"), (46.0, "100 → 0 %"))
TRANSIENT_LIMIT, RECOVERY_BAND, RECOVERY_LIMIT = 10.0, 1.0, 5.0


def start_figures(s):
    t, n = s["time"], [v / RPM for v in s["engine_speed"]]
    fuel = next(i for i, (m, p) in enumerate(zip(s["main_duration[1]"], s["pilot_duration[1]"])) if m + p > 0)
    idle = next(i for i, v in enumerate(n) if v >= 600.0)
    settled = [v for tt, v in zip(t, n) if tt > t[idle] + 3.0]
    return {
        "fuel_from": n[max(fuel - 1, 0)],
        "fuel_at": t[fuel],
        "idle_at": t[idle],
        "idle_fluctuation": max(abs(v - 600.0) for v in settled) / 6.0,
    }


def step_figures(recording):
    t, n = recording["time"], [v / RPM for v in recording["crank_speed"]]
    mean = [v / RPM for v in recording["engine_speed"]]
    steps = []
    for at, label in LOAD_STEPS:
        window = [i for i, tt in enumerate(t) if at <= tt < at + 10.0]
        peak = max((n[i] - 1500.0 for i in window), key=abs)
        outside = [t[i] for i in window if abs(mean[i] - 1500.0) > RECOVERY_BAND * 15.0]
        steps.append({"label": label, "time": at, "transient": peak / 15.0, "recovery": (max(outside) - at) if outside else 0.0})
    return steps


def dead_injector_figures(d):
    t = d["time"]
    flagged = next((tt for tt, s in zip(t, d["cylinder_status[7]"]) if s == 2), None)
    speed = [v / RPM for tt, v in zip(t, d["engine_speed"]) if tt > 35.0]
    return {
        "flagged_at": flagged,
        "ratio": d["fuel_ratio[7]"][-1],
        "speed_min": min(speed),
        "speed_max": max(speed),
        "alarm": int(d["alarm"][-1]),
        "shutdown": int(d["shutdown"][-1]),
    }


def society_lines(start, steps, dead):
    lines = [
        f"start: injection from {start['fuel_from']:.0f} r/min at {start['fuel_at']:.2f} s, 600 r/min at "
        f"{start['idle_at']:.2f} s, idle fluctuation {start['idle_fluctuation']:.2f} % (limit 1 %)"
    ]
    for s in steps:
        lines.append(
            f"load step {s['label']}: transient {s['transient']:+.1f} % (limit {TRANSIENT_LIMIT:.0f} %), back within "
            f"{RECOVERY_BAND:.0f} % after {s['recovery']:.2f} s (limit {RECOVERY_LIMIT:.0f} s)"
        )
    flagged = f"{dead['flagged_at']:.2f} s" if dead["flagged_at"] is not None else "never"
    lines.append(
        f"dead injector A7 at 30 s: flagged at {flagged}, fuel ratio {dead['ratio']:.2f}, speed "
        f"{dead['speed_min']:.1f}..{dead['speed_max']:.1f} r/min, alarm {dead['alarm']}, shutdown {dead['shutdown']}"
    )
    return lines


def report(settings, lines, rows, figures):
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, cwd=ROOT).stdout.strip()
    out = ["# CHD622V20 / CUC co-simulation: the paper's experiments", ""]
    out += [
        f"Run {datetime.datetime.now().strftime('%Y-%m-%d %H:%M')} from commit `{commit or 'unknown'}` with the "
        f"{settings['master']} master (`scripts/demo{' --fmpy' if settings['master'] == 'fmpy' else ''}"
        f"{' --quick' if settings['quick'] else ''}`). Communication step 1 ms; default injector spread, TDC offsets and "
        "1 % cyclic variation; warm start at 1500 r/min except the start from rest. Scenario files: "
        "`master/scenarios/*.json`, the comparison's in `out/cv_*.json`.",
        "",
        "## Speed governing (classification-society figures)",
        "",
    ]
    out += [f"- {line}" for line in lines]
    out += ["", f"![start and idle]({figures['19a'].name})", "", f"![load steps]({figures['19b'].name})", ""]
    out += [
        "## Cylinder uniformity",
        "",
        f"Cross-cylinder CV of each cylinder's mean over the last 10 s of {settings['seconds']:.0f} s "
        "(strategy 0: governor and base map only; 1: exhaust temperature; 2: cylinder pressure).",
        "",
        "| load | strategy | CV IMEP | CV p_max | CV T_ex | IMEP vs open loop |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows:
        open_loop = next(o["cv_imep"] for o in rows if o["load"] == r["load"] and o["strategy"] == 0)
        change = f"{r['cv_imep'] / open_loop - 1:+.0%}" if r["strategy"] else ""
        out.append(f"| {r['load']} % | {r['strategy']} | {r['cv_imep']:.3%} | {r['cv_pmax']:.3%} | {r['cv_tex']:.3%} | {change} |")
    out += [
        "",
        f"![per-cylinder values at rated load]({figures['20'].name})",
        "",
        f"![CV against load]({figures['21'].name})",
        "",
        "The pressure loop's residual CV of IMEP (about 0.08 % in 60 s runs) is the metric's noise floor: 1 % cyclic "
        "variation over the ~125 cycles of 10 s; the exhaust-temperature loop ends a few hundredths above it. The spread of p_max falls little above 25 % load with either loop, "
        "because injectors that flow more inject at a higher rate (README, 'The controller').",
        "",
    ]
    (OUT / "report.md").write_text("\n".join(out))


def main():
    quick = "--quick" in sys.argv
    master = "fmpy" if "--fmpy" in sys.argv else "native"
    seconds = 30.0 if quick else 60.0
    jobs = [(json.loads((SCENARIOS / f"{name}.json").read_text()), name) for name in ("start_and_idle", "load_steps", "dead_injector")]
    jobs += [(cv_table.scenario(load, s, seconds), f"cv_{int(load * 100)}_{s}") for load in cv_table.LOADS for s in cv_table.STRATEGIES]
    print(f"running {len(jobs)} scenarios through the {master} master ...", flush=True)
    recordings = run_all(jobs, master)
    start = start_figures(recordings["start_and_idle"])
    steps = step_figures(recordings["load_steps"])
    dead = dead_injector_figures(recordings["dead_injector"])
    lines = society_lines(start, steps, dead)
    print("\n".join(lines))
    rows, means = cv_table.table_from(recordings, seconds)
    cv_table.write(rows)
    figures = {
        "19a": demo_figures.start_and_idle(recordings["start_and_idle"], start, OUT / "fig19a_start_and_idle.png"),
        "19b": demo_figures.load_steps(recordings["load_steps"], steps, OUT / "fig19b_load_steps.png"),
        "20": demo_figures.cylinders_at_rated(means, OUT / "fig20_cylinders_at_rated_load.png"),
        "21": demo_figures.cv_against_load(rows, OUT / "fig21_cv_against_load.png"),
    }
    report({"master": master, "quick": quick, "seconds": seconds}, lines, rows, figures)
    for path in list(figures.values()) + [OUT / "report.md"]:
        print(f"wrote {path.relative_to(ROOT)}")


if __name__ == "__main__":
    main()

"""Sweeps over many engine variants on Dask (`dask.distributed`): each variant is one engine
(its injector spread, TDC offsets, cyclic variation and thermocouple faults drawn from the
sweep's seed) at one load under one strategy, run as a task through the native master
(`cuc-master`, default) or fmpy. One row per variant goes to a CSV file as results arrive; a
sweep that is stopped resumes where it was (finished variants are not run again); a failed task
is retried once. A `LocalCluster` by default, any running scheduler when its address is given.

    python -m cuc_cosim.sweep run SPEC.json [--engine FMU] [--controller FMU] [--cuc-master PATH]
                                            [--scheduler tcp://host:8786] [--workers N]
    python -m cuc_cosim.sweep summary RESULTS.csv [--figure out.png]
    python -m cuc_cosim.sweep table RESULTS.csv [--compact]    (an error-kinds sweep's Markdown)
    python -m cuc_cosim.sweep check RESULTS.csv                (its flags; exit 1 if any)

A sweep definition (JSON): `name`, `engines` (how many engines), `seed`, `loads` (fractions of
rated torque), `strategies`, `stop_time`, `step`, `master` ("native" or "fmpy"),
`injector_spread` (standard deviation of each injector's deviation, drawn per engine),
`tdc_spread` (rad), `cyclic_variation` (a value or a list to choose from per engine),
`thermocouple_fault_probability` (per sensor), `controller_parameters` (overrides), `window`
(seconds averaged for "after"), `as_built` (false: every other kind of the as-built engine,
docs/as-built-engine.md, at its ideal value, the flow-spread engines the sweep was made for;
true: at the FMU's as-built defaults), `kinds` (instead of the injector, TDC, fault and as_built
fields: the error-kinds benchmark, cuc_cosim.error_kinds: every kind's engines, each kind alone
and then together), `output` (the CSV), and where the FMUs and the native
master are: `engine` and `controller` (paths of the FMUs, required; `--engine`/`--controller`
override) and `cuc_master` (default: $CUC_MASTER, else `cuc-master` on the PATH;
`--cuc-master` overrides). Relative paths are taken from the working directory; a remote
scheduler's workers need the same paths."""

import argparse
import csv
import json
import math
import os
import pathlib
import random
import sys
import tempfile
import time

from . import error_kinds, locations, masters, metrics
from .engines import FLOW_SPREAD_ONLY
from .metrics import CYLINDERS
from .rating import RATED_TORQUE

# the fields of the fleet's engines, which a definition with `kinds` draws its own way
FLEET_FIELDS = ("injector_spread", "tdc_spread", "thermocouple_fault_probability", "as_built")
# the paper's bar: residual CV of IMEP of the exhaust-temperature loop at most 0.199 %
PAPER_BAR = 0.00199
DEFAULTS = {
    "name": "sweep",
    "engines": 8,
    "seed": 1,
    "loads": [1.0],
    "strategies": [1],
    "stop_time": 60.0,
    "step": 1e-3,
    "master": "native",
    "injector_spread": 0.02,
    "tdc_spread": 0.0,
    "cyclic_variation": 0.01,
    "thermocouple_fault_probability": 0.0,
    "controller_parameters": {},
    "window": 10.0,
    "as_built": False,
    "kinds": None,
    "output": "out/sweep.csv",
    "engine": None,
    "controller": None,
    "cuc_master": None,
}
COLUMNS = [
    "variant", "engine", "load", "strategy", "seed", "cyclic_variation", "injector_sd", "injector_max",
    "failed_sensors", "cv_imep_before", "cv_imep_after", "cv_pmax_before", "cv_pmax_after", "cv_tex_before",
    "cv_tex_after", "convergence_time", "misfire_flags", "fuel_ratio_min", "fuel_ratio_max", "fuel_ratios", "wall_time",
]


def load_spec(path):
    spec = dict(DEFAULTS)
    given = json.loads(pathlib.Path(path).read_text())
    unknown = sorted(set(given) - set(DEFAULTS))
    if unknown:
        raise ValueError(f"sweep definition: unknown field {unknown[0]!r}")
    spec.update(given)
    if spec["master"] not in masters.MASTERS:
        raise ValueError("sweep definition: master is native or fmpy")
    if spec["kinds"] is not None:
        both = [f for f in FLEET_FIELDS if f in given]
        if both:
            raise ValueError(f"sweep definition: {both[0]!r} is not a field of an error-kinds sweep (kinds draws every table)")
        error_kinds.kinds(spec)
    return spec


def columns(spec):
    """The results CSV's columns."""
    return error_kinds.COLUMNS if spec["kinds"] is not None else COLUMNS


def located(spec):
    """The spec with the absolute paths of the FMUs and of the native master (when it runs);
    raises locations.NotFound saying what is missing and how to give it."""
    out = dict(spec)
    for role in ("engine", "controller"):
        out[role] = locations.fmu(role, spec[role], f'give --{role} PATH or "{role}" in the sweep definition')
    if spec["master"] == "native":
        out["cuc_master"] = locations.native_master(spec["cuc_master"])
    return out


def engine(spec, index):
    """The engine parameters of engine `index`: drawn from the sweep's seed only, so a variant is
    the same whichever worker runs it and whenever."""
    rng = random.Random(spec["seed"] * 1_000_003 + index)
    deviation = [max(-0.3, min(0.3, rng.gauss(0.0, spec["injector_spread"]))) for _ in CYLINDERS]
    tdc = [rng.gauss(0.0, spec["tdc_spread"]) if spec["tdc_spread"] > 0 else 0.0 for _ in CYLINDERS]
    choices = spec["cyclic_variation"] if isinstance(spec["cyclic_variation"], list) else [spec["cyclic_variation"]]
    cyclic = rng.choice(choices)
    faults = [1 if rng.random() < spec["thermocouple_fault_probability"] else 0 for _ in CYLINDERS]
    values = {} if spec["as_built"] else dict(FLOW_SPREAD_ONLY)
    values.update({"seed": rng.randrange(1, 2**31 - 1), "cyclic_variation": cyclic})
    for k in CYLINDERS:
        values[f"injector_deviation[{k}]"] = deviation[k - 1]
        values[f"tdc_offset[{k}]"] = tdc[k - 1]
    return values, faults


def variants(spec):
    """Every (engine, load, strategy) of the sweep, numbered (an error-kinds sweep: every (kind,
    engine, load, strategy))."""
    if spec["kinds"] is not None:
        return error_kinds.variants(spec)
    out = []
    for e in range(spec["engines"]):
        for load in spec["loads"]:
            for strategy in spec["strategies"]:
                out.append({"variant": len(out), "engine": e, "load": load, "strategy": strategy})
    return out


def scenario(spec, v, values, faults, output, names=None, every=0.05):
    """The scenario of variant `v` for its engine's parameter `values` and sensor `faults`,
    recording `names` (default: what a fleet's row needs) every `every` s."""
    events = [{"time": 1.0, "variable": f"thermocouple_fault[{k}]", "value": f} for k, f in zip(CYLINDERS, faults) if f]
    names = names or [f"{g}[{k}]" for g in ("imep", "p_max", "T_ex", "fuel_ratio", "cylinder_status") for k in CYLINDERS]
    return {
        "engine": spec["engine"],
        "controller": spec["controller"],
        "stop_time": spec["stop_time"],
        "step": spec["step"],
        "engine_parameters": values,
        "controller_parameters": {"strategy": v["strategy"], **spec["controller_parameters"]},
        "profiles": {"start_request": [[0, 1]], "load_torque": [[0, 0], [4, v["load"] * RATED_TORQUE]]},
        "events": events,
        "record": {"every": every, "variables": names, "output": str(output)},
    }


def run_variant(spec, v):
    """Runs one variant and returns its row (parameters and metrics)."""
    started = time.perf_counter()
    spec = located(spec)
    if spec["kinds"] is not None:
        return run_kind_variant(spec, v, started)
    values, faults = engine(spec, v["engine"])
    with tempfile.TemporaryDirectory(prefix="cuc-sweep-") as tmp:
        output = pathlib.Path(tmp) / "run.csv"
        command = masters.command(spec["master"], spec["cuc_master"])
        try:
            recording = masters.run(scenario(spec, v, values, faults, output), pathlib.Path(tmp) / "scenario.json", command)
        except masters.MasterError as e:
            raise RuntimeError(f"variant {v['variant']}: {e}") from None
    t = recording["time"]
    end = spec["stop_time"]
    window = spec["window"]
    # before: the open-loop spread once the load is in (4..10 s, before any compensation step)
    before = metrics.rows_between(t, 6.0, min(10.0, end))
    after = metrics.rows_after(t, end - window)
    deviations = [values[f"injector_deviation[{k}]"] for k in CYLINDERS]
    ratios = [recording[f"fuel_ratio[{k}]"][-1] for k in CYLINDERS]
    row = {
        **v,
        "seed": values["seed"],
        "cyclic_variation": values["cyclic_variation"],
        "injector_sd": metrics.standard_deviation(deviations),
        "injector_max": max(abs(d) for d in deviations),
        "failed_sensors": sum(faults),
        "cv_imep_before": metrics.cross_cylinder_cv(recording, "imep", before) if before else float("nan"),
        "cv_imep_after": metrics.cross_cylinder_cv(recording, "imep", after),
        "cv_pmax_before": metrics.cross_cylinder_cv(recording, "p_max", before) if before else float("nan"),
        "cv_pmax_after": metrics.cross_cylinder_cv(recording, "p_max", after),
        "cv_tex_before": metrics.cross_cylinder_cv(recording, "T_ex", before) if before else float("nan"),
        "cv_tex_after": metrics.cross_cylinder_cv(recording, "T_ex", after),
        "convergence_time": metrics.convergence_time(t, [recording[f"fuel_ratio[{k}]"] for k in CYLINDERS]),
        "misfire_flags": sum(1 for k in CYLINDERS if recording[f"cylinder_status[{k}]"][-1] == 2),
        "fuel_ratio_min": min(ratios),
        "fuel_ratio_max": max(ratios),
        "fuel_ratios": " ".join(f"{r:.5f}" for r in ratios),
        "wall_time": time.perf_counter() - started,
    }
    return row


def run_kind_variant(spec, v, started):
    """Runs one variant of an error-kinds sweep and returns its row."""
    values = error_kinds.engine(spec, v["kind"], v["engine"])
    with tempfile.TemporaryDirectory(prefix="cuc-sweep-") as tmp:
        output = pathlib.Path(tmp) / "run.csv"
        command = masters.command(spec["master"], spec["cuc_master"])
        s = scenario(spec, v, values, [], output, error_kinds.recorded(), error_kinds.RECORD_EVERY)
        try:
            recording = masters.run(s, pathlib.Path(tmp) / "scenario.json", command)
        except masters.MasterError as e:
            raise RuntimeError(f"variant {v['variant']} ({v['kind']}): {e}") from None
    return error_kinds.row(spec, v, values, recording, time.perf_counter() - started)


def done_variants(path):
    if not pathlib.Path(path).exists():
        return set()
    with open(path) as f:
        return {int(r["variant"]) for r in csv.DictReader(f)}


def run(spec, scheduler=None, workers=None, progress=sys.stderr):
    """Runs every variant not yet in the output; returns how many ran now."""
    from dask.distributed import Client, LocalCluster, as_completed

    spec = located(spec)  # before any worker starts: a missing FMU or master fails once, here
    if spec["kinds"] is not None:
        for kind in error_kinds.kinds(spec):  # and a kind naming what the engine FMU lacks
            error_kinds.engine(spec, kind, 0)
    output = pathlib.Path(spec["output"])
    output.parent.mkdir(parents=True, exist_ok=True)
    finished = done_variants(output)
    todo = [v for v in variants(spec) if v["variant"] not in finished]
    total = len(variants(spec))
    print(f"{spec['name']}: {total} variants, {len(finished)} done before, {len(todo)} to run", file=progress)
    if not todo:
        return 0
    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    new_file = not output.exists()
    try:
        futures = client.map(run_variant, [spec] * len(todo), todo, retries=1, pure=False)
        with open(output, "a", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=columns(spec))
            if new_file:
                writer.writeheader()
            count = 0
            failures = []
            for future in as_completed(futures):
                try:
                    row = future.result()
                except Exception as e:  # a task that failed twice: reported, the others go on
                    failures.append(str(e))
                    print(f"\nfailed after a retry: {e}", file=progress)
                    continue
                writer.writerow({k: row[k] for k in columns(spec)})
                f.flush()
                count += 1
                done = len(finished) + count
                bar = "#" * (30 * done // total)
                print(f"\r[{bar:<30}] {done}/{total} variant {row['variant']} in {row['wall_time']:.1f} s", end="", file=progress, flush=True)
        print(file=progress)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    if failures:
        raise RuntimeError(f"{len(failures)} of {len(todo)} variants failed (run again to retry them): {failures[0]}")
    return count


def summary(path, figure=None):
    """Distribution of the residual CV of IMEP per strategy and load, the worst variants and the
    share of engines that meet the paper's bar; optionally a figure. Returns the table rows."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if rows and "kind" in rows[0]:
        print(error_kinds.markdown(rows), end="")
        return error_kinds.summarize(rows)[0]
    groups = {}
    for r in rows:
        groups.setdefault((int(r["strategy"]), float(r["load"])), []).append(r)
    table = []
    for (strategy, load), rs in sorted(groups.items()):
        after = sorted(float(r["cv_imep_after"]) for r in rs)
        n = len(after)
        table.append(
            {
                "strategy": strategy,
                "load": load,
                "variants": n,
                "median": after[n // 2],
                "p95": after[min(n - 1, math.ceil(0.95 * n) - 1)],
                "worst": after[-1],
                "meet_bar": sum(1 for a in after if a <= PAPER_BAR) / n,
                "misfire_flags": sum(int(r["misfire_flags"]) for r in rs),
            }
        )
    print("strategy  load   variants  CV IMEP after: median    95 %     worst   share ≤ 0.199 %  misfire flags")
    for t in table:
        print(
            f"{t['strategy']:8d}  {t['load']:4.2f}  {t['variants']:8d}  {t['median']:19.3%}  {t['p95']:7.3%}  {t['worst']:7.3%}"
            f"  {t['meet_bar']:15.0%}  {t['misfire_flags']:13d}"
        )
    worst = sorted(rows, key=lambda r: -float(r["cv_imep_after"]))[:5]
    print("worst variants: " + ", ".join(f"{r['variant']} (engine {r['engine']}, {float(r['cv_imep_after']):.3%})" for r in worst))
    if figure:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(8, 4))
        labels, data = [], []
        for (strategy, load), rs in sorted(groups.items()):
            labels.append(f"strategy {strategy}\n{load:.0%} load")
            data.append([100 * float(r["cv_imep_after"]) for r in rs])
        ax.boxplot(data, showfliers=True)
        ax.set_xticks(range(1, len(labels) + 1), labels, fontsize=8)
        ax.axhline(100 * PAPER_BAR, color="#c44e52", ls="--", lw=1, label="paper: 0.199 %")
        ax.set_ylabel("residual CV of IMEP [%]")
        ax.set_title(f"{len(rows)} variants: cylinder uniformity after compensation", fontsize=10)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(figure, dpi=110)
        plt.close(fig)
    return table


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m cuc_cosim.sweep")
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run (or resume) a sweep")
    r.add_argument("spec")
    r.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster)")
    r.add_argument("--workers", type=int, help="LocalCluster workers (default: one per core)")
    r.add_argument("--engine", help="path of the engine FMU (overrides the definition's)")
    r.add_argument("--controller", help="path of the controller FMU (overrides the definition's)")
    r.add_argument("--cuc-master", help=f"path of the native master (default: ${locations.MASTER_VARIABLE}, else cuc-master on the PATH)")
    s = sub.add_parser("summary", help="summarize a sweep's results")
    s.add_argument("results")
    s.add_argument("--figure")
    t = sub.add_parser("table", help="an error-kinds sweep's results as Markdown (docs/benchmark.md)")
    t.add_argument("results")
    t.add_argument("--compact", action="store_true", help="only the kind × strategy table (the README's)")
    c = sub.add_parser("check", help="an error-kinds sweep's flags: loops worse than open loop, false misfire flags (exit 1 if any)")
    c.add_argument("results")
    args = parser.parse_args(argv)
    try:
        if args.command == "run":
            spec = load_spec(args.spec)
            for key in ("engine", "controller", "cuc_master"):
                if getattr(args, key):
                    spec[key] = getattr(args, key)
            run(spec, args.scheduler, args.workers)
            figure = None if spec["kinds"] is not None else str(pathlib.Path(spec["output"]).with_suffix(".png"))
            summary(spec["output"], figure)
        elif args.command in ("table", "check"):
            rows = error_kinds.read(args.results)
            if not rows or "kind" not in rows[0]:
                raise ValueError(f"{args.results}: not the results of an error-kinds sweep (no kind column)")
            if args.command == "check":
                print(error_kinds.markdown_check(rows))
                return 1 if any(error_kinds.check(rows)) else 0
            print(error_kinds.markdown(rows, compact_only=args.compact), end="")
        else:
            summary(args.results, args.figure)
    except (OSError, ValueError, RuntimeError) as e:
        print(f"sweep: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

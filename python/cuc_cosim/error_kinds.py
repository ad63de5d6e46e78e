"""The error-kinds benchmark: the controller judged on each kind of as-built error alone and on
all of them together (docs/benchmark.md). A sweep definition with `kinds` (see
scripts/sweeps/error_kinds.json) names each kind and how its per-cylinder tables are drawn:

    "kinds": {
      "flow":    {"injector_deviation": {"sd": 3, "unit": "%"}},
      "coking":  {"nozzle_coking": {"value": 8, "unit": "%", "count": 4}},
      ...
      "as_built": {"all_of": ["flow", "coking", ...]}
    }

A draw is `{"sd": σ}` (an independent normal draw per cylinder, mean 0) or `{"value": v,
"count": n}` (v on n cylinders chosen at random, 0 on the others); `unit` is the variable's unit
or one of its display units in the engine's model description (default: its SI unit). Every
draw is clipped to the variable's range as the model description gives it. `all_of` is the
union of other kinds' draws.

The engine of kind K and number i: every table any kind names is 0, but those K draws; the
imperfections every engine has (thermocouple lags, radiation, conduction and noise, the
pressure sensors' noise, the speed ring's tooth errors, the position effects along the banks)
keep the FMU's defaults; `cyclic_variation` is the definition's; `seed` is drawn per engine. Each
table is drawn from (sweep seed, i, parameter name) alone, and the seed from (sweep seed, i): so
engine i of `as_built` carries exactly the tables engine i of each single kind carries, with
the same cyclic-variation seed, and the kinds compare engine by engine.

Per run (the truth locals over the last `window` s): the CV across cylinders of each cylinder's
mean IMEP and p_max, the standard deviation across cylinders of the mean CA50 (degrees), the
mean `speed_cv`, the cylinders flagged as misfiring (`cylinder_status` 2) at the end and at any
recorded sample, each cylinder's final status and fuel ratio, wall time. `tables` and `check`
turn a results CSV into the Markdown report."""

import csv
import functools
import math
import random
import statistics
import xml.etree.ElementTree as ET
import zipfile

from . import metrics
from .metrics import CYLINDERS

COLUMNS = [
    "variant", "kind", "engine", "load", "strategy", "seed", "cyclic_variation", "stop_time", "window",
    "cv_imep", "cv_pmax", "ca50_sd", "speed_cv", "misfire_flags_end", "misfire_flags_any", "cylinder_status",
    "fuel_ratio_min", "fuel_ratio_max", "fuel_ratios", "wall_time",
]
# what the summary judges, with the column and how a table names it
JUDGED = [("cv_imep", "CV(IMEP)"), ("cv_pmax", "CV(p_max)"), ("ca50_sd", "CA50 SD")]
# strategy 1 or 2 worse than open loop by more than this (absolute CV of IMEP: 0.05 points)
WORSE_THAN_OPEN_LOOP = 0.0005
MISFIRE = 2
RECORD_EVERY = 0.05
DRAW_FIELDS = {"sd", "value", "count", "unit"}


@functools.lru_cache(maxsize=8)
def description(fmu):
    """{variable name: (unit, min, max)} and {unit: {display unit: (factor, offset)}} of the
    FMU's model description (its Real variables)."""
    with zipfile.ZipFile(fmu) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    units = {}
    for unit in root.iter("Unit"):
        units[unit.get("name")] = {d.get("name"): (float(d.get("factor", 1.0)), float(d.get("offset", 0.0))) for d in unit.iter("DisplayUnit")}
    variables = {}
    for sv in root.iter("ScalarVariable"):
        real = sv.find("Real")
        if real is not None:
            lo, hi = real.get("min"), real.get("max")
            variables[sv.get("name")] = (real.get("unit", ""), float(lo) if lo else -math.inf, float(hi) if hi else math.inf)
    return variables, units


def kinds(spec):
    """The definition's kinds as {kind: {parameter: draw}} in their order, `all_of` resolved;
    raises ValueError naming what is wrong."""
    given = spec["kinds"]
    if not isinstance(given, dict) or not given:
        raise ValueError("sweep definition: kinds is an object of kind names")
    out = {}
    for name, draws in given.items():
        if not isinstance(draws, dict) or not draws:
            raise ValueError(f"sweep definition: kind {name!r} is an object of parameters' draws or {{\"all_of\": [kinds]}}")
        if "all_of" in draws:
            if set(draws) != {"all_of"} or not isinstance(draws["all_of"], list):
                raise ValueError(f"sweep definition: kind {name!r}: all_of is a list of kinds defined before it, alone")
            union = {}
            for other in draws["all_of"]:
                if other not in out:
                    raise ValueError(f"sweep definition: kind {name!r}: {other!r} is not a kind defined before it")
                union.update(out[other])
            out[name] = union
            continue
        for parameter, draw in draws.items():
            unknown = sorted(set(draw) - DRAW_FIELDS) if isinstance(draw, dict) else ["(not an object)"]
            if unknown:
                raise ValueError(f"sweep definition: kind {name!r}, {parameter}: unknown field {unknown[0]!r}")
            if ("sd" in draw) == ("value" in draw) or ("count" in draw) != ("value" in draw):
                raise ValueError(f"sweep definition: kind {name!r}, {parameter}: a draw is {{\"sd\": σ}} or {{\"value\": v, \"count\": n}}")
            if "count" in draw and not (isinstance(draw["count"], int) and 0 <= draw["count"] <= len(CYLINDERS)):
                raise ValueError(f"sweep definition: kind {name!r}, {parameter}: count is a whole number 0..{len(CYLINDERS)}")
            if "sd" in draw and not draw["sd"] >= 0:
                raise ValueError(f"sweep definition: kind {name!r}, {parameter}: sd is not negative")
        out[name] = dict(draws)
    return out


def tables(definitions):
    """Every per-cylinder table any kind draws, in the order they first appear: the tables that
    are 0 on an engine whose kind does not draw them."""
    out = []
    for draws in definitions.values():
        out += [p for p in draws if p not in out]
    return out


def si(parameter, draw, fmu):
    """The draw's σ or value in the parameter's SI unit, and the parameter's range (from cylinder
    1's variable; all cylinders share it), from the FMU's model description."""
    variables, units = description(fmu)
    missing = [f"{parameter}[{k}]" for k in CYLINDERS if f"{parameter}[{k}]" not in variables]
    if missing:
        raise ValueError(f"error kinds: the engine FMU has no Real parameter {missing[0]}")
    unit, lo, hi = variables[f"{parameter}[1]"]
    given = draw.get("unit", unit)
    if given == unit:
        factor, offset = 1.0, 0.0
    elif given in units.get(unit, {}):
        factor, offset = units[unit][given]
    else:
        known = [unit, *units.get(unit, {})]
        raise ValueError(f"error kinds: {parameter} is in {unit!r}; a draw's unit is one of {known}, not {given!r}")
    if "sd" in draw:
        return {"sd": draw["sd"] / factor}, (lo, hi)
    return {"value": (draw["value"] - offset) / factor, "count": draw["count"]}, (lo, hi)


def draw_table(rng, draw, lo, hi):
    """One table of 20 cylinders (SI draw), clipped to [lo, hi]."""
    if "sd" in draw:
        raw = [rng.gauss(0.0, draw["sd"]) if draw["sd"] > 0 else 0.0 for _ in CYLINDERS]
    else:
        chosen = set(rng.sample(range(len(CYLINDERS)), draw["count"]))
        raw = [draw["value"] if i in chosen else 0.0 for i in range(len(CYLINDERS))]
    return [max(lo, min(hi, x)) for x in raw]


def engine(spec, kind, index):
    """The engine parameters of engine `index` of `kind`: drawn from the sweep's seed, the engine's
    number and each parameter's name only (the same whichever worker draws it, and the same
    tables in every kind that draws them)."""
    definitions = kinds(spec)
    if kind not in definitions:
        raise ValueError(f"error kinds: no kind {kind!r}")
    rng = random.Random(f"{spec['seed']}/{index}")
    values = {"seed": rng.randrange(1, 2**31 - 1)}
    choices = spec["cyclic_variation"] if isinstance(spec["cyclic_variation"], list) else [spec["cyclic_variation"]]
    values["cyclic_variation"] = rng.choice(choices)
    for parameter in tables(definitions):
        for k in CYLINDERS:
            values[f"{parameter}[{k}]"] = 0.0
    for parameter, draw in definitions[kind].items():
        draw, (lo, hi) = si(parameter, draw, spec["engine"])
        table = draw_table(random.Random(f"{spec['seed']}/{index}/{parameter}"), draw, lo, hi)
        for k, x in zip(CYLINDERS, table):
            values[f"{parameter}[{k}]"] = x
    return values


def variants(spec):
    """Every (kind, engine, load, strategy), numbered."""
    out = []
    for kind in kinds(spec):
        for e in range(spec["engines"]):
            for load in spec["loads"]:
                for strategy in spec["strategies"]:
                    out.append({"variant": len(out), "kind": kind, "engine": e, "load": load, "strategy": strategy})
    return out


def recorded():
    """What a run records."""
    return [f"{g}[{k}]" for g in ("imep", "p_max", "ca50", "fuel_ratio", "cylinder_status") for k in CYLINDERS] + ["speed_cv"]


def row(spec, v, values, recording, wall_time):
    """The results row of variant `v` from its recording."""
    t = recording["time"]
    window = metrics.rows_after(t, spec["stop_time"] - spec["window"])
    status = [recording[f"cylinder_status[{k}]"] for k in CYLINDERS]
    ratios = [recording[f"fuel_ratio[{k}]"][-1] for k in CYLINDERS]
    ca50 = metrics.cylinder_means(recording, "ca50", window)
    return {
        **v,
        "seed": values["seed"],
        "cyclic_variation": values["cyclic_variation"],
        "stop_time": spec["stop_time"],
        "window": spec["window"],
        "cv_imep": metrics.cross_cylinder_cv(recording, "imep", window),
        "cv_pmax": metrics.cross_cylinder_cv(recording, "p_max", window),
        "ca50_sd": math.degrees(metrics.standard_deviation(ca50)),
        "speed_cv": sum(recording["speed_cv"][i] for i in window) / len(window),
        "misfire_flags_end": sum(1 for s in status if s[-1] == MISFIRE),
        "misfire_flags_any": sum(1 for s in status if MISFIRE in s),
        "cylinder_status": " ".join(str(int(s[-1])) for s in status),
        "fuel_ratio_min": min(ratios),
        "fuel_ratio_max": max(ratios),
        "fuel_ratios": " ".join(f"{r:.5f}" for r in ratios),
        "wall_time": wall_time,
    }


# the report


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def ordered(values):
    """Distinct values in the order they first appear."""
    out = []
    for x in values:
        if x not in out:
            out.append(x)
    return out


def statistics_of(rows):
    """{column: (median, worst, worst's engine)} over `rows` for each judged column; the median
    of an even count is the mean of the middle two."""
    out = {}
    for column, _ in JUDGED:
        values = [float(r[column]) for r in rows]
        worst = max(range(len(rows)), key=lambda i: values[i])
        out[column] = (statistics.median(values), values[worst], int(rows[worst]["engine"]))
    return out


def summarize(rows):
    """The full table (kind × load × strategy) and the compact one (kind × strategy, over every
    engine and load): lists of {kind, load (None in the compact), strategy, runs, engines, column:
    (median, worst, worst's engine)}."""
    full, compact = [], []
    for kind in ordered(r["kind"] for r in rows):
        of_kind = [r for r in rows if r["kind"] == kind]
        for strategy in sorted({int(r["strategy"]) for r in of_kind}):
            of_strategy = [r for r in of_kind if int(r["strategy"]) == strategy]
            engines = len({r["engine"] for r in of_strategy})
            compact.append({"kind": kind, "load": None, "strategy": strategy, "runs": len(of_strategy), "engines": engines, **statistics_of(of_strategy)})
        for load in sorted({float(r["load"]) for r in of_kind}):
            for strategy in sorted({int(r["strategy"]) for r in of_kind}):
                group = [r for r in of_kind if float(r["load"]) == load and int(r["strategy"]) == strategy]
                if group:
                    full.append({"kind": kind, "load": load, "strategy": strategy, "runs": len(group), "engines": len(group), **statistics_of(group)})
    return full, compact


def check(rows):
    """What the benchmark flags: every (kind, load, engine) where strategy 1 or 2 ends above
    strategy 0 by more than 0.05 points of CV(IMEP), and every run with a misfire flag (none of
    these engines misfires, so each flag is false)."""
    open_loop = {(r["kind"], float(r["load"]), int(r["engine"])): float(r["cv_imep"]) for r in rows if int(r["strategy"]) == 0}
    worse = []
    for r in rows:
        key = (r["kind"], float(r["load"]), int(r["engine"]))
        if int(r["strategy"]) in (1, 2) and key in open_loop and float(r["cv_imep"]) - open_loop[key] > WORSE_THAN_OPEN_LOOP:
            worse.append({"kind": key[0], "load": key[1], "engine": key[2], "strategy": int(r["strategy"]), "cv_imep": float(r["cv_imep"]), "open_loop": open_loop[key]})
    misfires = []
    for r in rows:
        if int(r["misfire_flags_any"]) > 0:
            status = r["cylinder_status"].split()
            flagged = [k for k, s in zip(CYLINDERS, status) if int(s) == MISFIRE]
            misfires.append({"kind": r["kind"], "load": float(r["load"]), "engine": int(r["engine"]), "strategy": int(r["strategy"]),
                             "end": int(r["misfire_flags_end"]), "any": int(r["misfire_flags_any"]), "cylinders_at_end": flagged})
    kinds_ = ordered(r["kind"] for r in rows)
    order = lambda x: (kinds_.index(x["kind"]), x["load"], x["engine"], x["strategy"])  # noqa: E731
    return sorted(worse, key=order), sorted(misfires, key=order)


def cylinder_name(k):
    return f"{'AB'[(k - 1) // 10]}{(k - 1) % 10 + 1}"


def load_name(x):
    return f"{100 * x:.0f} %"


def percent(x):
    return f"{100 * x:.2f} %"


def degrees(x):
    return f"{x:.2f}°"


FORMAT = {"cv_imep": percent, "cv_pmax": percent, "ca50_sd": degrees}


def markdown_table(groups, with_load):
    """A Markdown table of summarize's groups: each judged figure as median / worst (engine)."""
    head = ["kind", *(["load"] if with_load else []), "strategy", "runs"] + [f"{label} median / worst (engine)" for _, label in JUDGED]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for g in groups:
        cells = [g["kind"], *([load_name(g["load"])] if with_load else []), str(g["strategy"]), str(g["runs"])]
        for column, _ in JUDGED:
            median, worst, engine = g[column]
            f = FORMAT[column]
            cells.append(f"{f(median)} / {f(worst)} ({engine})")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def markdown_check(rows):
    worse, misfires = check(rows)
    lines = [f"Strategy 1 or 2 above open loop by more than {100 * WORSE_THAN_OPEN_LOOP:.2f} points of CV(IMEP): "
             + (f"{len(worse)}" if worse else "none")]
    if worse:
        lines += ["", "| kind | load | engine | strategy | CV(IMEP) | open loop |", "|---|---|---|---|---|---|"]
        lines += [f"| {w['kind']} | {load_name(w['load'])} | {w['engine']} | {w['strategy']} | {percent(w['cv_imep'])} | {percent(w['open_loop'])} |" for w in worse]
    lines += ["", "False misfire flags (`cylinder_status` 2 on any recorded sample): " + (f"{len(misfires)} runs" if misfires else "none")]
    if misfires:
        lines += ["", "| kind | load | engine | strategy | flagged at any time | at the end |", "|---|---|---|---|---|---|"]
        lines += [f"| {m['kind']} | {load_name(m['load'])} | {m['engine']} | {m['strategy']} | {m['any']} | {', '.join(cylinder_name(k) for k in m['cylinders_at_end']) or '–'} |" for m in misfires]
    return "\n".join(lines)


def plural(n, noun):
    return f"{n} {noun}{'' if n == 1 else 's'}"


def describe(rows):
    """One line saying what the results are: runs, kinds, engines, loads, strategies, run length."""
    kinds_ = ordered(r["kind"] for r in rows)
    engines = len({r["engine"] for r in rows})
    loads = sorted({float(r["load"]) for r in rows})
    strategies = sorted({int(r["strategy"]) for r in rows})
    stops = sorted({float(r["stop_time"]) for r in rows})
    windows = sorted({float(r["window"]) for r in rows})
    wall = [float(r["wall_time"]) for r in rows]
    return (f"{len(rows)} runs: {plural(len(kinds_), 'kind')} ({', '.join(kinds_)}) × {plural(engines, 'engine')} × loads "
            f"{', '.join(load_name(x) for x in loads)} × strategies {', '.join(map(str, strategies))}; "
            f"{' / '.join(f'{s:g}' for s in stops)} s each, figures over the last {' / '.join(f'{w:g}' for w in windows)} s; "
            f"wall time per run median {statistics.median(wall):.1f} s (one worker each)")


def markdown(rows, compact_only=False):
    """The report: what the results are, the compact table, then (unless `compact_only`) the full
    table and the check."""
    full, compact = summarize(rows)
    parts = [describe(rows), "", markdown_table(compact, with_load=False)]
    if not compact_only:
        parts += ["", markdown_table(full, with_load=True), "", markdown_check(rows)]
    return "\n".join(parts) + "\n"

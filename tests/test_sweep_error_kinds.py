"""The error-kinds benchmark's machinery (cuc_cosim.error_kinds, scripts/sweeps/error_kinds*.json):
the drawn engines have each kind's statistics as the definition states them in its units (σ
within sampling tolerance over many engines, exactly 4 coked nozzles, every other table 0, the
same seed the same engine, `as_built` the union of the single kinds), draws stay inside the
model description's ranges, bad definitions are refused with the reason, the summary's medians
and worst engines and the check are right on synthetic rows, the table command prints them, and
one short real run of the CI definition's smallest part gives a complete row. No test here
asserts how well the controller does: the benchmark reports that."""

import csv
import json
import math
import pathlib
import statistics

import pytest

from cuc_cosim import error_kinds, sweep

ROOT = pathlib.Path(__file__).resolve().parent.parent
SPECS = ROOT / "scripts" / "sweeps"
CYLINDERS = range(1, 21)
# the benchmark's kinds in SI, as the brief of the benchmark states them (the definition gives
# them in display units: %, ms, deg, bar)
EXPECTED_SD = {
    "injector_deviation": 0.03,
    "injector_delay": 15e-6,
    "tdc_offset": math.radians(0.3),
    "thermocouple_bias": 8.0,
    "pressure_sensor_gain": 0.02,
    "pressure_sensor_offset": 0.3e5,
    "port_flow_deviation": 0.02,
}
KIND_TABLES = {
    "flow": ["injector_deviation"],
    "delay": ["injector_delay"],
    "coking": ["nozzle_coking"],
    "tdc": ["tdc_offset"],
    "thermocouple_bias": ["thermocouple_bias"],
    "pressure_sensor": ["pressure_sensor_gain", "pressure_sensor_offset"],
    "port_flow": ["port_flow_deviation"],
}
ALL_TABLES = [t for ts in KIND_TABLES.values() for t in ts]
MANY = 250  # engines per kind for the statistics: 5000 draws per table


@pytest.fixture(scope="module")
def spec(engine_fmu):
    s = sweep.load_spec(SPECS / "error_kinds.json")
    s["engine"] = engine_fmu
    return s


def table(values, name):
    return [values[f"{name}[{k}]"] for k in CYLINDERS]


def test_the_definitions_name_the_benchmark(spec):
    assert list(error_kinds.kinds(spec)) == [*KIND_TABLES, "as_built"]
    assert (spec["engines"], spec["seed"], spec["loads"], spec["strategies"], spec["stop_time"], spec["window"]) == (10, 2112, [0.25, 0.5, 0.75, 1.0], [0, 1, 2], 90.0, 10.0)
    assert spec["output"] == "out/sweep_error_kinds.csv"
    assert len(sweep.variants(spec)) == 8 * 10 * 4 * 3
    ci = sweep.load_spec(SPECS / "error_kinds_ci.json")
    assert ci["kinds"] == spec["kinds"], "the CI definition runs the same kinds"
    assert (ci["engines"], ci["loads"], ci["strategies"]) == (1, [1.0], [0, 1, 2])


@pytest.mark.parametrize("kind", list(KIND_TABLES))
def test_each_kind_draws_its_tables_with_its_statistics_and_zeroes_the_others(spec, kind):
    engines = [error_kinds.engine(spec, kind, i) for i in range(MANY)]
    for values in engines:
        # only the kinds' tables, the seed and the cyclic variation are set: every other
        # imperfection keeps the FMU's default
        assert set(values) == {"seed", "cyclic_variation"} | {f"{t}[{k}]" for t in ALL_TABLES for k in CYLINDERS}
        assert values["cyclic_variation"] == 0.01
        for other in ALL_TABLES:
            if other not in KIND_TABLES[kind]:
                assert table(values, other) == [0.0] * 20, other
    for name in KIND_TABLES[kind]:
        draws = [x for values in engines for x in table(values, name)]
        n = len(draws)
        if name == "nozzle_coking":
            for values in engines:
                coked = [x for x in table(values, name) if x != 0.0]
                assert coked == [pytest.approx(0.08, abs=1e-15)] * 4
            # the four are chosen at random: every nozzle is coked in about a fifth of the engines
            counts = [sum(1 for values in engines if values[f"{name}[{k}]"] != 0) for k in CYLINDERS]
            assert all(abs(c - MANY / 5) < 5 * math.sqrt(MANY * 0.2 * 0.8) for c in counts), counts
            continue
        sd = EXPECTED_SD[name]
        # the sample's standard deviation has a relative standard error of 1/sqrt(2n) (1 %)
        assert statistics.pstdev(draws) == pytest.approx(sd, rel=5 / math.sqrt(2 * n)), name
        assert abs(statistics.fmean(draws)) < 5 * sd / math.sqrt(n), name
        assert len(set(draws)) == n, "independent draws"
        # independent across cylinders: the correlation of neighbours is of order 1/sqrt(engines)
        a = [values[f"{name}[{k}]"] for values in engines for k in range(1, 20)]
        b = [values[f"{name}[{k + 1}]"] for values in engines for k in range(1, 20)]
        assert abs(statistics.correlation(a, b)) < 5 / math.sqrt(len(a)), name


def test_the_same_seed_gives_the_same_engine_and_as_built_is_every_kind_at_once(spec):
    for i in (0, 7):
        assert error_kinds.engine(spec, "as_built", i) == error_kinds.engine(dict(spec), "as_built", i)
        union = error_kinds.engine(spec, "as_built", i)
        for kind, names in KIND_TABLES.items():
            alone = error_kinds.engine(spec, kind, i)
            assert alone["seed"] == union["seed"], "one engine seed in every kind"
            for name in names:
                assert table(alone, name) == table(union, name), (kind, name)
    one, other = error_kinds.engine(spec, "flow", 0), error_kinds.engine(spec, "flow", 1)
    assert one["seed"] != other["seed"] and table(one, "injector_deviation") != table(other, "injector_deviation")
    reseeded = error_kinds.engine(dict(spec, seed=2113), "flow", 0)
    assert table(reseeded, "injector_deviation") != table(one, "injector_deviation")
    assert all(1 <= error_kinds.engine(spec, "flow", i)["seed"] < 2**31 - 1 for i in range(50))


def test_draws_are_clipped_to_the_model_descriptions_ranges(spec):
    wide = dict(spec, kinds={"wide": {"port_flow_deviation": {"sd": 1.0}, "nozzle_coking": {"value": 0.9, "count": 3}}})
    values = error_kinds.engine(wide, "wide", 0)
    flows = table(values, "port_flow_deviation")
    assert all(-0.3 <= x <= 0.3 for x in flows) and {-0.3, 0.3} & set(flows), flows  # modelDescription: -0.3 .. 0.3
    assert sorted(table(values, "nozzle_coking"))[-3:] == [0.5] * 3  # modelDescription: max 0.5


@pytest.mark.parametrize(
    "kinds, field, message",
    [
        ({"a": {"injector_deviation": {"sd": 0.1, "mean": 1}}}, None, "unknown field 'mean'"),
        ({"a": {"injector_deviation": {"value": 0.1}}}, None, "a draw is"),
        ({"a": {"injector_deviation": {"sd": 1, "unit": "deg"}}}, None, "a draw's unit is one of \\['1', '%'\\], not 'deg'"),
        ({"a": {"injector_deviaton": {"sd": 0.01}}}, None, "no Real parameter injector_deviaton\\[1\\]"),
        ({"a": {"nozzle_coking": {"value": 0.1, "count": 21}}}, None, "count is a whole number"),
        ({"all": {"all_of": ["a"]}}, None, "'a' is not a kind defined before it"),
        ({"a": {"injector_deviation": {"sd": 0.01}}}, "tdc_spread", "'tdc_spread' is not a field of an error-kinds sweep"),
    ],
)
def test_a_bad_kind_is_refused_with_the_reason(spec, tmp_path, kinds, field, message):
    given = {"kinds": kinds, "engine": spec["engine"]}
    if field:
        given[field] = 0.001
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(given))
    with pytest.raises(ValueError, match=message):
        s = sweep.load_spec(path)
        for kind in error_kinds.kinds(s):
            error_kinds.engine(s, kind, 0)


# the summary on synthetic rows


def synthetic_rows():
    """Two kinds, two loads, strategies 0 and 2, three engines, with CVs that make the medians and
    worst engines known: cv_imep = base + engine / 1000, base by kind, load and strategy."""
    rows = []
    for kind, kind_base in (("flow", 0.02), ("tdc", 0.01)):
        for load in (0.5, 1.0):
            for strategy in (0, 2):
                for e in range(3):
                    base = kind_base * (1.0 if strategy == 0 else 0.1) + (0.001 if load == 1.0 else 0.0)
                    cv_imep = base + e / 1000
                    if (kind, load, strategy, e) == ("tdc", 1.0, 2, 1):
                        cv_imep = 0.02  # the loop ends 0.9 points above open loop (0.011): flagged
                    misfire = (kind, load, strategy, e) == ("flow", 0.5, 0, 2)
                    rows.append({
                        "variant": len(rows), "kind": kind, "engine": e, "load": load, "strategy": strategy,
                        "seed": 1, "cyclic_variation": 0.01, "stop_time": 90.0, "window": 10.0,
                        "cv_imep": cv_imep, "cv_pmax": 0.005 + (2 - e) / 1000, "ca50_sd": 0.1 * (e + 1),
                        "speed_cv": 0.01, "misfire_flags_end": 1 if misfire else 0, "misfire_flags_any": 2 if misfire else 0,
                        "cylinder_status": " ".join(["2" if misfire and k == 12 else "0" for k in CYLINDERS]),
                        "fuel_ratio_min": 1.0, "fuel_ratio_max": 1.0, "fuel_ratios": " ".join(["1.00000"] * 20), "wall_time": 4.0,
                    })
    return rows


def written(rows, path):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=error_kinds.COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    return error_kinds.read(path)


def test_the_summary_gives_the_median_and_the_worst_engine(tmp_path):
    rows = written(synthetic_rows(), tmp_path / "r.csv")
    full, compact = error_kinds.summarize(rows)
    assert [(g["kind"], g["load"], g["strategy"], g["runs"]) for g in full] == [
        (k, l, s, 3) for k in ("flow", "tdc") for l in (0.5, 1.0) for s in (0, 2)
    ]
    g = next(g for g in full if (g["kind"], g["load"], g["strategy"]) == ("flow", 1.0, 0))
    assert g["cv_imep"] == pytest.approx((0.022, 0.023, 2))  # median engine 1, worst engine 2
    assert g["cv_pmax"] == pytest.approx((0.006, 0.007, 0))  # the worst p_max is engine 0's
    assert g["ca50_sd"] == pytest.approx((0.2, 0.3, 2))
    g = next(g for g in full if (g["kind"], g["load"], g["strategy"]) == ("tdc", 1.0, 2))
    assert g["cv_imep"] == pytest.approx((0.004, 0.02, 1))
    assert [(g["kind"], g["load"], g["strategy"], g["runs"], g["engines"]) for g in compact] == [
        ("flow", None, 0, 6, 3), ("flow", None, 2, 6, 3), ("tdc", None, 0, 6, 3), ("tdc", None, 2, 6, 3)
    ]
    # flow, strategy 0 over both loads: 0.020 0.021 0.022 0.021 0.022 0.023 -> median 0.0215
    assert compact[0]["cv_imep"] == pytest.approx((0.0215, 0.023, 2))
    # tdc, strategy 2: 0.001 0.002 0.003 and 0.002 0.020 (engine 1) 0.004 -> median 0.0025
    assert compact[3]["cv_imep"] == pytest.approx((0.0025, 0.02, 1))


def test_the_check_lists_loops_worse_than_open_loop_and_false_misfire_flags(tmp_path):
    rows = written(synthetic_rows(), tmp_path / "r.csv")
    worse, misfires = error_kinds.check(rows)
    assert [(w["kind"], w["load"], w["engine"], w["strategy"]) for w in worse] == [("tdc", 1.0, 1, 2)]
    assert worse[0]["cv_imep"] == pytest.approx(0.02) and worse[0]["open_loop"] == pytest.approx(0.012)
    assert [(m["kind"], m["load"], m["engine"], m["strategy"], m["any"], m["cylinders_at_end"]) for m in misfires] == [("flow", 0.5, 2, 0, 2, [12])]
    # 0.05 points is the threshold: 0.04 above open loop is not flagged
    near = [dict(r, cv_imep=float(r["cv_imep"]) + (0.0004 if int(r["strategy"]) == 2 and r["kind"] == "flow" else 0.0)) for r in rows if r["kind"] == "flow"]
    assert error_kinds.check(near)[0] == []


def test_the_table_command_prints_the_report(tmp_path, capsys):
    path = tmp_path / "r.csv"
    written(synthetic_rows(), path)
    assert sweep.main(["table", str(path)]) == 0
    out = capsys.readouterr().out
    assert out.startswith("24 runs: 2 kinds (flow, tdc) × 3 engines × loads 50 %, 100 % × strategies 0, 2; 90 s each, figures over the last 10 s")
    assert "| kind | strategy | runs | CV(IMEP) median / worst (engine) | CV(p_max) median / worst (engine) | CA50 SD median / worst (engine) |" in out
    assert "| flow | 0 | 6 | 2.15 % / 2.30 % (2) | 0.60 % / 0.70 % (0) | 0.20° / 0.30° (2) |" in out
    assert "| tdc | 100 % | 2 | 3 | 0.40 % / 2.00 % (1) |" in out
    assert "| tdc | 100 % | 1 | 2 | 2.00 % | 1.20 % |" in out
    assert "| flow | 50 % | 2 | 0 | 2 | B2 |" in out
    assert sweep.main(["table", str(path), "--compact"]) == 0
    compact = capsys.readouterr().out
    assert "| flow | 0 | 6 |" in compact and "| load |" not in compact and "| tdc | 100 % |" not in compact and "misfire" not in compact
    assert sweep.main(["check", str(path)]) == 1
    assert "False misfire flags (`cylinder_status` 2 on any recorded sample): 1 runs" in capsys.readouterr().out
    clean = [r for r in synthetic_rows() if r["kind"] == "flow" and not int(r["misfire_flags_any"])]
    written(clean, tmp_path / "clean.csv")
    assert sweep.main(["check", str(tmp_path / "clean.csv")]) == 0
    assert sweep.main(["table", str(ROOT / "tests" / "test_sweep.py")]) == 1  # not a results CSV


# one short real run of the CI definition's smallest part


@pytest.fixture(scope="module")
def ran(tmp_path_factory, engine_fmu, controller_fmu, native_master):
    out = tmp_path_factory.mktemp("error_kinds")
    s = sweep.load_spec(SPECS / "error_kinds_ci.json")
    s.update({
        "kinds": {"pressure_sensor": s["kinds"]["pressure_sensor"]},
        "strategies": [0, 2], "stop_time": 30.0, "window": 10.0,
        "output": str(out / "results.csv"), "engine": engine_fmu, "controller": controller_fmu, "cuc_master": native_master,
    })
    assert sweep.run(s, workers=1) == 2
    return s, error_kinds.read(s["output"])


def test_a_variant_rerun_here_gives_the_row_its_worker_wrote(ran):
    spec, rows = ran
    v = error_kinds.variants(spec)[1]
    here = sweep.run_variant(spec, v)
    there = next(r for r in rows if int(r["variant"]) == 1)
    for key in error_kinds.COLUMNS:
        if key != "wall_time":
            assert str(here[key]) == there[key] or float(here[key]) == float(there[key]), key


def test_a_short_real_run_gives_a_complete_row_per_variant(ran, tmp_path, capsys):
    spec, rows = ran
    assert [(r["kind"], int(r["engine"]), float(r["load"]), int(r["strategy"])) for r in sorted(rows, key=lambda r: int(r["variant"]))] == [
        ("pressure_sensor", 0, 1.0, 0), ("pressure_sensor", 0, 1.0, 2)
    ]
    assert list(rows[0]) == error_kinds.COLUMNS
    for r in rows:
        assert r["seed"] == str(error_kinds.engine(spec, "pressure_sensor", 0)["seed"])
        for column in ("cv_imep", "cv_pmax", "ca50_sd", "speed_cv", "wall_time"):
            assert math.isfinite(float(r[column])) and float(r[column]) > 0, column
        assert 0 <= int(r["misfire_flags_end"]) <= int(r["misfire_flags_any"]) <= 20
        status = r["cylinder_status"].split()
        assert len(status) == 20 and set(status) <= {"0", "1", "2"}
        assert int(r["misfire_flags_end"]) == status.count("2")
        ratios = [float(x) for x in r["fuel_ratios"].split()]
        assert len(ratios) == 20 and min(ratios) == pytest.approx(float(r["fuel_ratio_min"]), abs=1e-5)
    open_loop = next(r for r in rows if r["strategy"] == "0")
    assert open_loop["fuel_ratios"] == " ".join(["1.00000"] * 20), "open loop moves no ratio"
    assert sweep.main(["table", spec["output"]]) == 0
    out = capsys.readouterr().out
    assert out.startswith("2 runs: 1 kind (pressure_sensor) × 1 engine × loads 100 % × strategies 0, 2; 30 s each")
    # a row per strategy in the summary and in the summary by load
    assert out.count("| pressure_sensor | 0 | 1 |") + out.count("| pressure_sensor | 2 | 1 |") == 2
    assert out.count("| pressure_sensor | 100 % | 0 | 1 |") + out.count("| pressure_sensor | 100 % | 2 | 1 |") == 2

"""The main job in its short form (`python -m cuc_cosim.demo --quick` on the checkout's FMUs,
scenario files and native master, as scripts/demo runs it: the same experiments, the comparison
runs 75 s, the last 10 s averaged, through the native master): it writes every
figure and the report, the table has every load and strategy, and in that time both loops
already make every load's IMEP and exhaust temperatures more uniform than open loop, the
pressure loop's IMEP the most, and leave p_max no less uniform; the start, the load steps and
the dead injector meet their rules."""

import csv
import subprocess
import sys

import pytest

from conftest import ROOT

OUT = ROOT / "out"
FIGURES = ["fig19a_start_and_idle.png", "fig19b_load_steps.png", "fig20_cylinders_at_rated_load.png", "fig21_cv_against_load.png"]


@pytest.fixture(scope="module")
def demo(engine_fmu, controller_fmu, native_master):
    for name in FIGURES + ["report.md", "cv_table.csv"]:
        (OUT / name).unlink(missing_ok=True)
    paths = ["--engine", engine_fmu, "--controller", controller_fmu, "--cuc-master", native_master]
    paths += ["--scenarios", str(ROOT / "master" / "scenarios"), "--out", str(OUT)]
    done = subprocess.run([sys.executable, "-m", "cuc_cosim.demo", "--quick"] + paths, cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done.stdout


@pytest.fixture(scope="module")
def table(demo):
    with open(OUT / "cv_table.csv") as f:
        rows = list(csv.DictReader(f))
    return {(int(r["load"]), int(r["strategy"])): {k: float(r[k]) for k in ("cv_imep", "cv_pmax", "cv_tex")} for r in rows}


def test_every_figure_and_the_report_are_written(demo):
    for name in FIGURES:
        data = (OUT / name).read_bytes()
        assert data.startswith(b"\x89PNG") and len(data) > 20_000, name
    report = (OUT / "report.md").read_text()
    for name in FIGURES:
        assert f"]({name})" in report
    assert "| 100 % | 2 |" in report and "--quick" in report


def test_the_table_has_every_load_and_strategy(table):
    assert sorted(table) == [(load, s) for load in (25, 50, 75, 100) for s in (0, 1, 2)]
    assert all(0.0 <= v < 0.1 for row in table.values() for v in row.values())


@pytest.mark.parametrize("load", [25, 50, 75, 100])
def test_every_effect_points_the_right_way(table, load):
    open_loop, exhaust, pressure = table[(load, 0)], table[(load, 1)], table[(load, 2)]
    assert exhaust["cv_imep"] < 0.5 * open_loop["cv_imep"]
    assert pressure["cv_imep"] < exhaust["cv_imep"]
    # the exhaust loop balances work through the speed and the temperatures, not the
    # temperatures themselves: balanced work leaves them at about half of open loop's spread
    # (the pressure loop's engine, whose IMEP is the most uniform: at rated load 0.56 of open
    # loop's), and the exhaust loop's own residual work adds to that (at rated load IMEP 0.29 %,
    # T_ex 0.72 of open loop's)
    assert exhaust["cv_tex"] < 0.75 * open_loop["cv_tex"]
    # the pressure loop balances work, not temperature: what is left is the type's exhaust
    # pattern (the position effects along the banks; 0.6 % at rated, half of open loop's)
    assert pressure["cv_tex"] < open_loop["cv_tex"]
    assert exhaust["cv_pmax"] <= open_loop["cv_pmax"] * 1.05
    assert pressure["cv_pmax"] <= open_loop["cv_pmax"] * 1.05


def test_the_printed_society_figures_meet_the_rules(demo):
    lines = {line.split(":")[0]: line for line in demo.splitlines()}
    start = lines["start"]
    assert float(start.split("idle fluctuation ")[1].split(" %")[0]) < 1.0
    for label in ("load step 0 → 50 %", "load step 100 → 0 %"):
        line = lines[label]
        transient = abs(float(line.split("transient ")[1].split(" %")[0]))
        recovery = float(line.split("after ")[1].split(" s")[0])
        assert transient < 10.0 and recovery < 5.0, line
    dead = lines["dead injector A7 at 30 s"]
    flagged = float(dead.split("flagged at ")[1].split(" s")[0])
    assert 30.0 < flagged < 40.0 and "alarm 0, shutdown 0" in dead, dead

"""The demo's strategy comparison (`scripts/cv_table.py --quick`: 30 s runs, the last 10 s
averaged, through the native master): the table has every load and strategy, and in that time
both loops already make every load's IMEP and exhaust temperatures more uniform than open
loop, the pressure loop's IMEP the most, and leave p_max no less uniform."""

import csv
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def table():
    subprocess.run([sys.executable, str(ROOT / "scripts" / "cv_table.py"), "--quick"], check=True, cwd=ROOT, capture_output=True)
    with open(ROOT / "out" / "cv_table.csv") as f:
        rows = list(csv.DictReader(f))
    return {(int(r["load"]), int(r["strategy"])): {k: float(r[k]) for k in ("cv_imep", "cv_pmax", "cv_tex")} for r in rows}


def test_the_table_has_every_load_and_strategy(table):
    assert sorted(table) == [(load, s) for load in (25, 50, 75, 100) for s in (0, 1, 2)]
    assert all(0.0 <= v < 0.1 for row in table.values() for v in row.values())


@pytest.mark.parametrize("load", [25, 50, 75, 100])
def test_every_effect_points_the_right_way(table, load):
    open_loop, exhaust, pressure = table[(load, 0)], table[(load, 1)], table[(load, 2)]
    assert exhaust["cv_imep"] < 0.5 * open_loop["cv_imep"]
    assert pressure["cv_imep"] < exhaust["cv_imep"]
    assert exhaust["cv_tex"] < 0.5 * open_loop["cv_tex"]
    assert pressure["cv_tex"] < 0.5 * open_loop["cv_tex"]
    assert exhaust["cv_pmax"] <= open_loop["cv_pmax"] * 1.05
    assert pressure["cv_pmax"] <= open_loop["cv_pmax"] * 1.05

"""A small sweep on a Dask LocalCluster (two workers, 8 variants: 4 engines x 2 strategies,
short runs with a quick compensation): every variant's row arrives exactly once, a variant's
result does not depend on which worker ran it (rerun here in this process, it gives the same
row), a resumed sweep runs only what is missing, and the summary and the figure come out with
the loops better than the open-loop spread they started from."""

import csv
import json

import pytest

from cuc_cosim import locations, sweep

METRICS = ["cv_imep_before", "cv_imep_after", "cv_pmax_after", "cv_tex_after", "fuel_ratio_min", "fuel_ratio_max", "fuel_ratios", "misfire_flags"]


@pytest.fixture(scope="module")
def spec(tmp_path_factory, engine_fmu, controller_fmu, native_master):
    out = tmp_path_factory.mktemp("sweep")
    spec = dict(sweep.DEFAULTS)
    spec.update(
        {
            "name": "test",
            "engines": 4,
            "seed": 11,
            "loads": [1.0],
            "strategies": [1, 2],
            "stop_time": 24.0,
            "window": 4.0,
            "injector_spread": 0.03,
            "controller_parameters": {
                "exhaust_valid_delay": 4.0,
                "compensation_interval": 3.0,
                "pressure_interval": 2.0,
                # the pressure loop's twenty cut-outs within 10 s
                "pressure_cut_spacing": 0.2,
            },
            "output": str(out / "results.csv"),
            "engine": engine_fmu,
            "controller": controller_fmu,
            "cuc_master": native_master,
        }
    )
    (out / "spec.json").write_text(json.dumps(spec))
    return spec


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def swept(spec):
    ran = sweep.run(spec, workers=2)
    return ran, rows(spec["output"])


def test_every_variant_arrives_once(swept):
    ran, results = swept
    assert ran == 8
    assert sorted(int(r["variant"]) for r in results) == list(range(8))
    assert {(int(r["engine"]), int(r["strategy"])) for r in results} == {(e, s) for e in range(4) for s in (1, 2)}


def test_a_variant_does_not_depend_on_its_worker(spec, swept):
    _, results = swept
    for variant in (0, 5):
        here = sweep.run_variant(spec, sweep.variants(spec)[variant])
        there = next(r for r in results if int(r["variant"]) == variant)
        for key in METRICS:
            written = there[key]
            assert str(here[key]) == written or float(here[key]) == float(written), (variant, key, here[key], written)


def test_the_loops_improve_every_engine(swept):
    _, results = swept
    # in these few quick steps at rated load strategy 1 removes about half (its speed stage sees a
    # quarter of a pattern there: docs/speed-stage.md), strategy 2 nearly all
    left = {"1": 0.6, "2": 0.5}
    for r in results:
        assert float(r["cv_imep_after"]) < left[r["strategy"]] * float(r["cv_imep_before"]), r["variant"]
        assert int(r["misfire_flags"]) == 0


def test_a_resumed_sweep_runs_only_what_is_missing(spec, swept):
    _, results = swept
    kept = [r for r in results if int(r["variant"]) not in (2, 6)]
    with open(spec["output"], "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(results[0]))
        writer.writeheader()
        writer.writerows(kept)
    assert sweep.run(spec, workers=2) == 2
    again = rows(spec["output"])
    assert sorted(int(r["variant"]) for r in again) == list(range(8))
    assert sweep.run(spec, workers=2) == 0, "nothing left to run"


def test_the_summary_has_every_group_and_a_figure(spec, swept, tmp_path):
    figure = tmp_path / "sweep.png"
    table = sweep.summary(spec["output"], str(figure))
    assert [(t["strategy"], t["variants"]) for t in table] == [(1, 4), (2, 4)]
    assert all(t["median"] <= t["p95"] <= t["worst"] for t in table)
    assert figure.read_bytes().startswith(b"\x89PNG")


def test_a_bad_definition_is_refused_with_the_reason(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps({"engines": 2, "enigne_count": 3}))
    with pytest.raises(ValueError, match="enigne_count"):
        sweep.load_spec(path)


def test_a_missing_fmu_or_master_is_refused_before_any_variant_runs(spec, tmp_path, monkeypatch):
    missing = str(tmp_path / "nowhere.fmu")
    with pytest.raises(locations.NotFound, match="engine FMU not found: .*nowhere.fmu"):
        sweep.run(dict(spec, engine=missing, output=str(tmp_path / "a.csv")), workers=1)
    with pytest.raises(locations.NotFound, match='no controller FMU given: give --controller PATH or "controller"'):
        sweep.run(dict(spec, controller=None, output=str(tmp_path / "b.csv")), workers=1)
    monkeypatch.delenv("CUC_MASTER", raising=False)
    monkeypatch.setenv("PATH", str(tmp_path))
    with pytest.raises(locations.NotFound, match="cuc-master not found: put it on the PATH, set CUC_MASTER"):
        sweep.run(dict(spec, cuc_master=None, output=str(tmp_path / "c.csv")), workers=1)
    assert not any((tmp_path / name).exists() for name in ("a.csv", "b.csv", "c.csv"))


def test_a_failing_variant_is_reported_and_the_others_are_kept(spec, tmp_path):
    # strategy 7 does not exist: the controller FMU refuses it, so those variants fail (twice)
    broken = dict(spec, engines=2, strategies=[1, 7], output=str(tmp_path / "broken.csv"))
    with pytest.raises(RuntimeError, match="2 of 4 variants failed"):
        sweep.run(broken, workers=2)
    kept = rows(broken["output"])
    assert sorted(int(r["strategy"]) for r in kept) == [1, 1]

"""The controller's uniformity functions in closed loop with the plant, through fmpy on the
packed FMUs at a 1 ms communication step, from a warm start with the default injector spread
and cyclic variation. CV of IMEP is the spread across cylinders of each cylinder's IMEP
averaged over the last 10 s (the paper's evaluation); likewise for p_max and the exhaust
temperature.

These claims were measured on the flow-spread-only engine (injector spread and cyclic variation,
perfect sensors, the type's position effects along the banks, no other kind of error), so every
run here sets that engine explicitly (cuc_cosim.engines.FLOW_SPREAD_ONLY); how the controller does
on the as-built default is reported in docs/as-built-engine.md (scripts/as_built_cv.py)."""

import numpy as np
import pytest

from cuc_cosim import Pair, metrics
from cuc_cosim.engines import FLOW_SPREAD_ONLY
from cuc_cosim.rating import RATED_SPEED, RATED_TORQUE, RPM

IMEP = [f"imep[{k}]" for k in range(1, 21)]
PMAX = [f"p_max[{k}]" for k in range(1, 21)]
TEX = [f"T_ex[{k}]" for k in range(1, 21)]
LOADS = [0.25, 0.5, 0.75, 1.0]
STATUS = [f"cylinder_status[{k}]" for k in range(1, 21)]
RATIO = [f"fuel_ratio[{k}]" for k in range(1, 21)]
# what strategy 1 leaves of the open-loop spread at most (measured: see docs/speed-stage.md)
STRATEGY_1_LEFT = 0.35
# what strategy 2 leaves at most (docs/pressure-loop.md), in runs of 90 s: its cut-out
# calibration takes the first 45 s
STRATEGY_2_LEFT = 0.1
PRESSURE_SECONDS = 90.0


def run(engine, controller, load, strategy, seconds=60.0, events=(), record=(), engine_values=None, step=1e-3,
        controller_values=None):
    """Runs the pair at `load` with `strategy`; `events` are (time, engine variable, value).
    Returns the cross-cylinder CVs of the last 10 s (`imep`, `pmax`, `tex`) and the recording
    of `record` over the whole run."""
    engine_values = {**FLOW_SPREAD_ONLY, **(engine_values or {})}
    controller_values = {"strategy": strategy, **(controller_values or {})}
    pair = Pair(engine, controller, engine_values=engine_values, controller_values=controller_values, step=step)
    pair.load = lambda t: load * RATED_TORQUE * min(t / 4.0, 1.0)
    traces = {}
    try:
        t = 0.0
        for at, name, value in sorted(events) + [(seconds - 10.0, None, None)]:
            chunk = pair.run(at - t, record=list(record), every=round(0.05 / step))
            for key, values in chunk.items():
                traces[key] = np.concatenate([traces.get(key, np.zeros(0)), values])
            t = at
            if name is not None:
                pair.engine.set(name, value)
        last = pair.run(seconds - t, record=IMEP + PMAX + TEX + list(record), every=round(0.005 / step))
    finally:
        pair.free()
    for key in record:
        traces[key] = np.concatenate([traces.get(key, np.zeros(0)), last[key]])
    traces["time"] = np.concatenate([traces.get("time", np.zeros(0)), last["time"]])
    cvs = {}
    for key, names in (("imep", IMEP), ("pmax", PMAX), ("tex", TEX)):
        cvs[key] = metrics.cv([last[name].mean() for name in names])
    # the spread the cylinders keep, less what 125 cycles' cyclic variation adds
    cvs["imep_systematic"] = metrics.systematic_cv([metrics.cycle_results(list(last[name])) for name in IMEP])
    return cvs, traces


@pytest.fixture(scope="module")
def cv(engine, controller):
    results = {}

    def get(load, strategy, key="imep"):
        if (load, strategy) not in results:
            seconds = PRESSURE_SECONDS if strategy == 2 else 60.0
            results[(load, strategy)] = run(engine, controller, load, strategy, seconds=seconds)[0]
        return results[(load, strategy)][key]

    return get


@pytest.mark.parametrize("load", LOADS)
def test_pressure_loop_removes_at_least_90_percent_of_the_spread(cv, load):
    # judged on the spread the cylinders keep (less what 10 s of 1 % cyclic variation alone give
    # the cylinders' means); what is left is the calibration's residual
    open_loop, closed = cv(load, 0, "imep_systematic"), cv(load, 2, "imep_systematic")
    assert open_loop > 0.01, "the default injector spread gives an IMEP spread above 1 %"
    assert closed < STRATEGY_2_LEFT * open_loop, f"{closed:.4%} vs open loop {open_loop:.4%} (raw {cv(load, 2):.4%})"


@pytest.mark.parametrize("load", LOADS)
def test_exhaust_temperature_and_speed_loop_removes_most_of_the_spread(cv, load):
    open_loop, closed = cv(load, 0), cv(load, 1)
    assert closed < STRATEGY_1_LEFT * open_loop, f"{closed:.4%} vs open loop {open_loop:.4%}"


def test_biased_thermocouples_do_not_unbalance_a_uniform_engine(engine, controller):
    # uniform injectors, thermocouples biased by a fixed draw of sd 8 K: the temperatures alone
    # would compensate the bias into the fuel; the speed stage sees uniform work and speed_cv
    # stays within its band. The fusion may still take the bias for work where the speed barely
    # contradicts it (here two steps from 18 s): speed_cv then rises, the counter goes back to
    # the open-loop ratios, and every ratio is 1 from 40 s on
    bias = np.random.default_rng(3).normal(0.0, 8.0, 20)
    values = {**{f"injector_deviation[{k}]": 0.0 for k in range(1, 21)},
              **{f"thermocouple_bias[{k}]": b for k, b in zip(range(1, 21), bias)}}
    on, d = run(engine, controller, 1.0, 1, engine_values=values, record=RATIO + ["speed_cv"])
    off, _ = run(engine, controller, 1.0, 1, engine_values=values, controller_values={"speed_stage": False})
    assert on["imep"] < 0.006 and off["imep"] > 2.0 * on["imep"], (on["imep"], off["imep"])
    band = float(next(v.start for v in controller.md.modelVariables if v.name == "speed_cv_band"))
    assert d["speed_cv"].max() < band, (d["speed_cv"].max(), band)
    late = d["time"] >= 40.0
    assert all((d[r][late] == 1.0).all() for r in RATIO)


@pytest.mark.parametrize("load", [0.5, 1.0])
def test_one_thermocouple_far_off_is_status_3_and_the_others_still_balance(cv, engine, controller, load):
    # one thermocouple 45 K high: the speed stage finds it an outlier of the fit, reports it and
    # weights it down, and the loop balances the engine on the others (measured 0.42 % at 50 %
    # load and 0.51 % at rated, of 1.75 and 1.66 %); with its bias taken as every reading's
    # noise the loop moved no ratio at all
    sensor = 5
    on, d = run(engine, controller, load, 1, seconds=90.0, engine_values={f"thermocouple_bias[{sensor}]": 45.0},
                record=STATUS)
    assert d[f"cylinder_status[{sensor}]"][-1] == 3
    assert all(not (d[f"cylinder_status[{k}]"] > 0).any() for k in range(1, 21) if k != sensor)
    assert on["imep"] < STRATEGY_1_LEFT * cv(load, 0, "imep"), (on["imep"], cv(load, 0, "imep"))


@pytest.mark.parametrize("load", LOADS)
@pytest.mark.parametrize("strategy", [1, 2])
def test_peak_pressures_and_exhaust_temperatures_become_more_uniform_too(cv, load, strategy):
    # p_max falls least: unequal injection rates give unequal peaks at equal IMEP (README); the
    # exhaust temperatures keep the type's pattern along the banks (2.7 K rms at rated) and what
    # balanced work leaves of them: at rated load strategy 2 (IMEP 0.13 %) reads 0.55 of open
    # loop's spread, strategy 1 (IMEP 0.27 %) 0.68
    assert cv(load, strategy, "pmax") < cv(load, 0, "pmax")
    assert cv(load, strategy, "tex") < 0.75 * cv(load, 0, "tex")


def test_both_loops_also_work_at_a_tenth_of_a_millisecond(engine, controller):
    # the finest communication step of the issue, at rated load
    open_loop = run(engine, controller, 1.0, 0, step=1e-4)[0]["imep_systematic"]
    exhaust = run(engine, controller, 1.0, 1, step=1e-4)[0]["imep_systematic"]
    pressure = run(engine, controller, 1.0, 2, step=1e-4, seconds=PRESSURE_SECONDS)[0]["imep_systematic"]
    assert exhaust < STRATEGY_1_LEFT * open_loop and pressure < STRATEGY_2_LEFT * open_loop, (open_loop, exhaust, pressure)


@pytest.mark.parametrize("load, seed", [(1.0, 1), (0.25, 7)])
def test_a_dead_injector_is_flagged_shielded_and_the_speed_held(engine, controller, load, seed):
    dead = 6  # A7
    _, d = run(
        engine,
        controller,
        load,
        1,
        seconds=45.0,
        events=[(25.0, f"injector_deviation[{dead + 1}]", -1.0)],
        record=STATUS + RATIO + ["engine_speed", "alarm", "shutdown"],
        engine_values={"seed": seed},
    )
    t = d["time"]
    before = t < 25.0
    flagged = d[f"cylinder_status[{dead + 1}]"] == 2
    assert not flagged[before].any()
    first = t[np.argmax(flagged)]
    assert flagged.any() and first - 25.0 < 10.0, f"flagged at {first}"
    assert (d[f"fuel_ratio[{dead + 1}]"][t > first + 0.1] == 0.0).all(), "shielded: no injection"
    for k in range(1, 21):
        if k != dead + 1:
            assert (d[f"cylinder_status[{k}]"] == 0).all(), f"cylinder {k} flagged too"
    assert not d["shutdown"].any() and not d["alarm"].any(), "one misfire is within the alarm limit"
    late = t > 35.0
    speed = d["engine_speed"][late] / RPM
    assert np.abs(speed - RATED_SPEED / RPM).max() < 15.0, (speed.min(), speed.max())


@pytest.mark.parametrize("fault", [1, 2])
def test_a_failed_thermocouple_is_status_1_and_pushes_no_ratio(engine, controller, fault):
    sensor = 13  # B3
    _, d = run(
        engine,
        controller,
        0.75,
        1,
        seconds=50.0,
        events=[(12.0, f"thermocouple_fault[{sensor}]", fault)],
        record=STATUS + RATIO,
    )
    t = d["time"]
    status = d[f"cylinder_status[{sensor}]"]
    assert (status[t > 12.1] == 1).all(), "failed sensor reported from the first reading out of range"
    assert not (status == 2).any(), "a failed sensor is no misfire"
    ratio = d[f"fuel_ratio[{sensor}]"]
    # held where it was when the sensor failed (it only follows the centring of the others)
    assert np.abs(ratio[t > 12.1] - 1.0).max() < 0.01, (ratio.min(), ratio.max())
    for k in range(1, 21):
        if k != sensor:
            assert not (d[f"cylinder_status[{k}]"] > 0).any(), f"cylinder {k} flagged"

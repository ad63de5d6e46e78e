"""The plant's resolution is its own (at most 1 deg CA or 1e-4 s inside, half that in the
combustion window), not the master's: the same commands give the same engine whatever the
communication step from 1e-4 s to 0.1 s, through fmpy on the packed engine FMU. A step below
the model's own (1e-5 s) makes every sub-step that short, so the integration is finer there:
it agrees to the explicit-Euler error of the 1 deg step (about 1 % in IMEP)."""

import numpy as np
import pytest

from cuc_cosim import RATED_TORQUE

# a constant rated-point command set close to the base map (1500 r/min, 0.79 g per cylinder)
# on a shaft of very large inertia, so the speed stays at 1500 r/min without a governor
COMMANDS = {"rail_pump_command": 0.6, "load_torque": 0.5 * RATED_TORQUE, "load_inertia": 1.0e4}
for k in range(1, 21):
    COMMANDS[f"pilot_soi[{k}]"] = np.radians(14.0)
    COMMANDS[f"main_soi[{k}]"] = 0.0
    COMMANDS[f"pilot_duration[{k}]"] = 0.28e-3
    COMMANDS[f"main_duration[{k}]"] = 2.2e-3


def run(engine, step, seconds=1.0):
    slave = engine.slave(instance_name=f"step{step}")
    try:
        slave.start(values={**COMMANDS, "cyclic_variation": 0.0})
        n = int(round(seconds / step))
        for i in range(n):
            slave.fmu.doStep(i * step, step)
        names = ["engine_speed", "crank_angle", "boost_pressure", "rail_pressure"] + [f"imep[{k}]" for k in (1, 11)]
        return {name: slave.get(name) for name in names}
    finally:
        slave.free()


@pytest.fixture(scope="module")
def reference(engine):
    return run(engine, 1e-4)


@pytest.mark.parametrize("step", [1e-5, 1e-3, 0.01, 0.1])
def test_the_engine_does_not_depend_on_the_communication_step(engine, reference, step):
    result = run(engine, step)
    # sub-steps end exactly at each communication point, so only their split differs: the
    # shaft angle after 1 s agrees within a degree and the state within a few per mille
    difference = (result["crank_angle"] - reference["crank_angle"] + 2 * np.pi) % (4 * np.pi) - 2 * np.pi
    assert abs(difference) < np.radians(1.0), (result, reference)
    tolerance = 0.005 if step >= 1e-4 else 0.015
    for name in ("engine_speed", "boost_pressure", "rail_pressure", "imep[1]", "imep[11]"):
        assert abs(result[name] / reference[name] - 1.0) < tolerance, (name, result[name], reference[name])

"""Many instances in one process, FMU state save/restore and serialization, reset."""

import pytest
from fmpy.fmi1 import FMICallException

LAST_SUCCESSFUL_TIME = 2
H = 1e-4


def drive(slave, steps, t0=0.0):
    """Steps with the same input sequence every time; returns the final real outputs and locals."""
    for n in range(steps):
        t = t0 + n * H
        slave.set("load_torque" if "load_torque" in slave.vars else "speed_setpoint", 100.0 + (n % 7))
        slave.fmu.doStep(t, H)
    return slave.real_outputs()


def test_ten_instances_in_one_process_agree_with_one(either):
    alone = either.slave(instance_name="alone")
    alone.start()
    reference = drive(alone, 50)
    alone.free()
    slaves = [either.slave(instance_name=f"i{k}") for k in range(10)]
    for s in slaves:
        s.start()
    # interleaved stepping: instances must not share state
    for n in range(50):
        for s in slaves:
            s.set("load_torque" if "load_torque" in s.vars else "speed_setpoint", 100.0 + (n % 7))
            s.fmu.doStep(n * H, H)
    for s in slaves:
        assert s.real_outputs() == reference
        assert s.fmu.getRealStatus(LAST_SUCCESSFUL_TIME) == pytest.approx(50 * H, rel=1e-12)
        s.free()


def tunable_parameter(slave):
    return "seed" if "seed" in slave.vars else "strategy"


def test_state_get_set_continues_bit_for_bit(either):
    s = either.slave()
    s.start()
    drive(s, 20)
    p = tunable_parameter(s)
    s.set(p, 2)
    state = s.fmu.getFMUstate()
    after_save = drive(s, 30, t0=20 * H)
    s.set(p, 0)
    s.fmu.setFMUstate(state)
    assert s.fmu.getRealStatus(LAST_SUCCESSFUL_TIME) == pytest.approx(20 * H, rel=1e-12)
    assert s.get(p) == 2
    assert drive(s, 30, t0=20 * H) == after_save
    s.fmu.freeFMUstate(state)
    s.free()


def test_serialized_state_continues_in_a_fresh_instance(either):
    s = either.slave(instance_name="source")
    s.start()
    drive(s, 20)
    p = tunable_parameter(s)
    s.set(p, 2)
    state = s.fmu.getFMUstate()
    blob = s.fmu.serializeFMUstate(state)
    continued = drive(s, 30, t0=20 * H)

    fresh = either.slave(instance_name="fresh")
    restored = fresh.fmu.deSerializeFMUstate(blob)
    fresh.fmu.setFMUstate(restored)
    assert fresh.get(p) == 2
    assert fresh.fmu.getRealStatus(LAST_SUCCESSFUL_TIME) == pytest.approx(20 * H, rel=1e-12)
    assert drive(fresh, 30, t0=20 * H) == continued
    fresh.fmu.freeFMUstate(restored)
    s.fmu.freeFMUstate(state)
    s.free()
    fresh.free()


def test_corrupted_truncated_and_foreign_states_are_refused(engine, controller):
    s = engine.slave()
    s.start()
    blob = s.fmu.serializeFMUstate(s.fmu.getFMUstate())
    corrupted = bytearray(blob)
    corrupted[len(corrupted) // 2] ^= 0x5A
    for bad in (bytes(corrupted), blob[: len(blob) // 2], b"", b"not a state at all" * 4):
        with pytest.raises(FMICallException):
            s.fmu.deSerializeFMUstate(bad)
    assert any("corrupted" in m[2] for m in s.messages)
    c = controller.slave()
    c.start()
    with pytest.raises(FMICallException):
        c.fmu.deSerializeFMUstate(blob)
    assert any("another model" in m[2] for m in c.messages)
    s.fmu.doStep(0.0, H)  # still usable
    s.free()
    c.free()


def test_reset_returns_to_start_values(either):
    s = either.slave()
    p = tunable_parameter(s)
    start = s.md.modelVariables[s.vr(p)].start
    s.start(values={p: 2})
    drive(s, 10)
    s.fmu.reset()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    assert s.get(p) == int(start)
    s.fmu.exitInitializationMode()
    assert s.fmu.getRealStatus(LAST_SUCCESSFUL_TIME) == 0.0
    drive(s, 10)
    s.free()


def test_time_is_start_plus_steps(engine):
    s = engine.slave()
    s.start(start_time=1000.0)
    h = 1e-4
    t = 1000.0
    for n in range(10000):
        s.fmu.doStep(1000.0 + n * h, h)
    assert s.fmu.getRealStatus(LAST_SUCCESSFUL_TIME) == 1000.0 + 10000 * h
    s.free()

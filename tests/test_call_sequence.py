"""Illegal call sequences and bad arguments get fmi2Error and a log line naming the problem,
and the process and the instance live on."""

import math
from ctypes import byref, c_double, c_int, c_uint

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.logging import addLoggerProxy

FMI2_ERROR = 3


def refused(slave, call, *args):
    """Calls an fmpy method, expects fmi2Error, returns the error lines logged by the call."""
    before = len(slave.messages)
    with pytest.raises(FMICallException) as failure:
        call(*args)
    assert failure.value.status == FMI2_ERROR
    new = [m for m in slave.messages[before:] if m[0] >= FMI2_ERROR]
    assert new, "a refused call must say why"
    return " ".join(m[2] for m in new)


def test_wrong_guid_is_refused_with_a_log_line(engine):
    messages = []

    def log(env, name, status, category, message):
        messages.append(message.decode())

    logger = fmi2CallbackLoggerTYPE(log)
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = logger
    addLoggerProxy(byref(callbacks))
    fmu = FMU2Slave(
        guid="{00000000-0000-0000-0000-000000000000}",
        unzipDirectory=engine.dir,
        modelIdentifier=engine.md.coSimulation.modelIdentifier,
        instanceName="wrong-guid",
    )
    with pytest.raises(Exception):
        fmu.instantiate(callbacks=callbacks)
    assert any("GUID" in m and "does not match" in m for m in messages), messages
    fmu.freeLibrary()


def test_model_exchange_is_refused(engine):
    slave = engine.slave()
    component = slave.fmu.fmi2Instantiate(
        b"me", 0, engine.md.guid.encode(), b"file:///tmp", byref(slave.callbacks), 0, 0
    )
    assert component is None
    assert any("fmi2CoSimulation only" in m[2] for m in slave.messages)
    slave.free()


@pytest.mark.parametrize(
    "uri", ["file:/tmp/some%20dir/resources", "file:///tmp/x/resources", "file://localhost/tmp/x"]
)
def test_resource_uri_forms_are_accepted(engine, uri):
    slave = engine.slave()
    component = slave.fmu.fmi2Instantiate(
        b"uri", 1, engine.md.guid.encode(), uri.encode(), byref(slave.callbacks), 0, 0
    )
    assert component is not None
    assert not slave.errors()
    slave.fmu.fmi2FreeInstance(component)
    slave.free()


def test_illegal_sequences_are_refused_and_the_instance_goes_on(either):
    s = either.slave()
    fmu = s.fmu
    assert "not allowed in state Instantiated" in refused(s, fmu.doStep, 0.0, 1e-3)
    assert "fmi2ExitInitializationMode" in refused(s, fmu.exitInitializationMode)
    assert "not allowed" in refused(s, fmu.terminate)
    s.start()
    assert "fmi2SetupExperiment" in refused(s, fmu.setupExperiment, None, 0.0, None)
    assert "fmi2EnterInitializationMode" in refused(s, fmu.enterInitializationMode)
    fmu.doStep(0.0, 1e-3)
    fmu.terminate()
    assert "state Terminated" in refused(s, fmu.doStep, 1e-3, 1e-3)
    fmu.reset()
    s.start()
    fmu.doStep(0.0, 1e-3)
    s.free()


def test_time_must_match_and_steps_must_be_positive(either):
    s = either.slave()
    s.start()
    fmu = s.fmu
    fmu.doStep(0.0, 1e-3)
    assert "is not the FMU's time" in refused(s, fmu.doStep, 0.0, 1e-3)
    assert "is not the FMU's time" in refused(s, fmu.doStep, 0.5, 1e-3)
    assert "positive" in refused(s, fmu.doStep, 1e-3, 0.0)
    assert "positive" in refused(s, fmu.doStep, 1e-3, -1e-3)
    assert "positive" in refused(s, fmu.doStep, 1e-3, math.nan)
    fmu.doStep(1e-3, 2e-3)  # a different step size is fine
    assert abs(fmu.getRealStatus(2) - 3e-3) < 1e-15
    s.free()


def test_stop_time_is_enforced(engine):
    s = engine.slave()
    s.start(stop_time=0.01)
    s.fmu.doStep(0.0, 0.01)
    assert "passes the stop time" in refused(s, s.fmu.doStep, 0.01, 1e-3)
    s.free()


def test_unknown_value_references_are_refused(either):
    s = either.slave()
    s.start()
    fmu = s.fmu
    n = len(either.md.modelVariables)
    assert "unknown value reference" in refused(s, fmu.getReal, [n + 7])
    assert "unknown value reference" in refused(s, fmu.setReal, [123456], [1.0])
    assert "unknown value reference" in refused(s, fmu.getInteger, [n])
    assert "unknown value reference" in refused(s, fmu.getString, [0])
    real_vr = next(v.valueReference for v in either.md.modelVariables if v.type == "Real")
    assert "not Integer" in refused(s, fmu.getInteger, [real_vr])
    fmu.doStep(0.0, 1e-3)
    s.free()


def test_non_finite_and_out_of_range_values_are_refused_atomically(engine):
    s = engine.slave()
    s.start()
    load = s.get("load_torque")
    msg = refused(s, s.fmu.setReal, [s.vr("ambient_temperature"), s.vr("load_torque")], [300.0, math.nan])
    assert "load_torque" in msg and "not a finite number" in msg
    assert s.get("ambient_temperature") == 298.15, "a refused call writes nothing"
    assert "load_torque" in refused(s, s.fmu.setReal, [s.vr("load_torque")], [math.inf])
    assert "load_torque" in refused(s, s.fmu.setReal, [s.vr("load_torque")], [1e9])
    assert "main_duration[3]" in refused(s, s.fmu.setReal, [s.vr("main_duration[3]")], [1.0])
    assert "thermocouple_fault[2]" in refused(s, s.fmu.setInteger, [s.vr("thermocouple_fault[2]")], [7])
    assert s.get("load_torque") == load
    s.fmu.doStep(0.0, 1e-3)
    s.free()


def test_outputs_and_fixed_parameters_are_protected(engine):
    s = engine.slave()
    s.set("engine_inertia", 30.0)  # fixed parameters may be set before initialization
    s.start()
    assert s.get("engine_inertia") == 30.0
    assert "output" in refused(s, s.fmu.setReal, [s.vr("T_ex[1]")], [500.0])
    assert "local" in refused(s, s.fmu.setReal, [s.vr("imep[4]")], [1e6])
    assert "fixed parameter" in refused(s, s.fmu.setReal, [s.vr("engine_inertia")], [20.0])
    s.set("injector_deviation[5]", -1.0)  # tunable: a fault injected mid-run
    s.set("thermocouple_fault[5]", 1)
    assert s.get("injector_deviation[5]") == -1.0
    s.fmu.doStep(0.0, 1e-3)
    s.free()


def test_unsupported_functions_say_so(either):
    s = either.slave()
    s.start()
    fmu = s.fmu
    vr = (c_uint * 1)(0)
    order = (c_int * 1)(1)
    value = (c_double * 1)(0.0)
    assert "canInterpolateInputs" in refused(s, fmu.fmi2SetRealInputDerivatives, fmu.component, vr, 1, order, value)
    assert "directional" in refused(s, fmu.fmi2GetDirectionalDerivative, fmu.component, vr, 1, vr, 1, value, value)
    assert "cancel" in refused(s, fmu.fmi2CancelStep, fmu.component)
    fmu.doStep(0.0, 1e-3)
    s.free()


def test_debug_logging_categories(engine):
    s = engine.slave(logging_on=True)
    s.fmu.setDebugLogging(True, ["logCalls"])
    s.start()
    assert any(m[1] == "logCalls" and "fmi2ExitInitializationMode" in m[2] for m in s.messages)
    with pytest.raises(FMICallException):
        s.fmu.setDebugLogging(True, ["noSuchCategory"])
    assert any("unknown log category" in m[2] for m in s.messages)
    s.fmu.setDebugLogging(False, [])
    count = len(s.messages)
    s.fmu.doStep(0.0, 1e-3)
    assert len(s.messages) == count, "with logging off, nothing but errors is reported"
    s.free()


def test_percent_in_a_message_is_harmless(engine):
    s = engine.slave()
    s.start()
    refused(s, s.fmu.setDebugLogging, True, ["%s%n%s%d"])
    assert any("%s%n%s%d" in m[2] for m in s.messages)
    s.free()


# The FMI 2.0 co-simulation state machine (standard, section 4.2.4): in which states each
# function may be called. Written from the standard, independently of the FMU's own table.
SPEC = {
    "setupExperiment": {"Instantiated"},
    "enterInitializationMode": {"Instantiated"},
    "exitInitializationMode": {"InitializationMode"},
    "doStep": {"StepComplete"},
    "terminate": {"StepComplete"},
    "reset": {"Instantiated", "InitializationMode", "StepComplete", "Terminated"},
    "getReal": {"InitializationMode", "StepComplete", "Terminated"},
    "getInteger": {"InitializationMode", "StepComplete", "Terminated"},
    "getBoolean": {"InitializationMode", "StepComplete", "Terminated"},
    "setReal": {"Instantiated", "InitializationMode", "StepComplete"},
    "getFMUstate": {"Instantiated", "InitializationMode", "StepComplete", "Terminated"},
    "getRealStatus": {"StepComplete", "Terminated"},
}
STATES = ["Instantiated", "InitializationMode", "StepComplete", "Terminated"]


def reach(s, state):
    """Drives a fresh slave into `state` by the legal sequence."""
    if state == "Instantiated":
        return
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    if state == "InitializationMode":
        return
    s.fmu.exitInitializationMode()
    s.fmu.doStep(0.0, 1e-3)
    if state == "Terminated":
        s.fmu.terminate()


def attempt(s, function):
    fmu = s.fmu
    real_input = next(v for v in s.md.modelVariables if v.type == "Real" and v.causality == "input")
    integer = next(v.valueReference for v in s.md.modelVariables if v.type == "Integer")
    boolean = next(v.valueReference for v in s.md.modelVariables if v.type == "Boolean")
    calls = {
        "setupExperiment": lambda: fmu.setupExperiment(startTime=0.0),
        "enterInitializationMode": fmu.enterInitializationMode,
        "exitInitializationMode": fmu.exitInitializationMode,
        "doStep": lambda: fmu.doStep(1e-3, 1e-3),
        "terminate": fmu.terminate,
        "reset": fmu.reset,
        "getReal": lambda: fmu.getReal([real_input.valueReference]),
        "getInteger": lambda: fmu.getInteger([integer]),
        "getBoolean": lambda: fmu.getBoolean([boolean]),
        "setReal": lambda: fmu.setReal([real_input.valueReference], [float(real_input.start)]),
        "getFMUstate": lambda: fmu.freeFMUstate(fmu.getFMUstate()),
        "getRealStatus": lambda: fmu.getRealStatus(2),
    }
    try:
        calls[function]()
        return True
    except FMICallException:
        return False


@pytest.mark.parametrize("state", STATES)
@pytest.mark.parametrize("function", sorted(SPEC))
def test_every_call_in_every_state_follows_the_standard(either, state, function):
    s = either.slave()
    reach(s, state)
    before = len(s.messages)
    accepted = attempt(s, function)
    assert accepted == (state in SPEC[function]), f"{function} in {state}: accepted {accepted}"
    if not accepted:
        assert any(m[0] >= 3 and function[0:3] in m[2] or "not allowed" in m[2] for m in s.messages[before:]), "refused with a log line"
    s.free()

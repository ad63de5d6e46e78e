"""A fixed-step co-simulation master for the engine and controller FMUs through fmpy: each
controller output that is an engine input, and each engine output that is a controller input,
is exchanged at every communication point (Jacobi: both step from the same values)."""

import math

import numpy as np
from fmpy.fmi2 import fmi2Boolean, fmi2Integer, fmi2Real, fmi2ValueReference

RPM = math.pi / 30.0
RATED_TORQUE = 22_920.0

TYPES = ("Real", "Integer", "Boolean")
BUFFER = {"Real": fmi2Real, "Integer": fmi2Integer, "Boolean": fmi2Boolean}


class Link:
    """The variables named alike in `source` (with `source_causality`) and `target` (with
    `target_causality`), per type, with ctypes value-reference arrays and a value buffer
    allocated once: a transfer is one get and one set call per type, no Python lists."""

    def __init__(self, source, target, source_causality, target_causality):
        self.source, self.target = source, target
        self.parts = []
        for t in TYPES:
            pairs = [
                (v.valueReference, target.vars[v.name].valueReference)
                for v in source.md.modelVariables
                if v.type == t
                and v.causality == source_causality
                and v.name in target.vars
                and target.vars[v.name].causality == target_causality
            ]
            if not pairs:
                continue
            n = len(pairs)
            source_refs = (fmi2ValueReference * n)(*[a for a, _ in pairs])
            target_refs = (fmi2ValueReference * n)(*[b for _, b in pairs])
            buffer = (BUFFER[t] * n)()
            get = getattr(source.fmu, f"fmi2Get{t}")
            put = getattr(target.fmu, f"fmi2Set{t}")
            self.parts.append((get, put, source_refs, target_refs, n, buffer))

    def transfer(self):
        source, target = self.source.fmu.component, self.target.fmu.component
        for get, put, source_refs, target_refs, n, buffer in self.parts:
            get(source, source_refs, n, buffer)
            put(target, target_refs, n, buffer)


class Pair:
    """Engine and controller slaves, initialized and coupled; `run` advances both and records."""

    def __init__(self, engine, controller, engine_values=None, controller_values=None, step=1e-3):
        self.engine = engine.slave(instance_name="engine")
        self.controller = controller.slave(instance_name="controller")
        self.step = step
        # time = segment start + n·h within a segment of constant step, never accumulated
        self.segment_start = 0.0
        self.n = 0
        self.to_engine = Link(self.controller, self.engine, "output", "input")
        self.to_controller = Link(self.engine, self.controller, "output", "input")
        self.load = lambda t: 0.0
        self.engine.start(values=engine_values or {})
        self.to_controller.transfer()
        self.controller.start(values={"start_request": True, **(controller_values or {})})

    @property
    def time(self):
        return self.segment_start + self.n * self.step

    def set_step(self, step):
        """Changes the communication step from now on."""
        self.segment_start = self.time
        self.n = 0
        self.step = step

    def run(self, seconds, record=(), every=1):
        """Advances `seconds`; returns {name: array} of the engine's or controller's `record`
        variables every `every` steps (engine names first), with "time"."""
        rows = []
        refs = [(self.engine if n in self.engine.vars else self.controller, n) for n in record]
        steps = int(round(seconds / self.step))
        load_vr = (fmi2ValueReference * 1)(self.engine.vr("load_torque"))
        load = (fmi2Real * 1)()
        engine, controller = self.engine.fmu.component, self.controller.fmu.component
        set_real = self.engine.fmu.fmi2SetReal
        engine_step, controller_step = self.engine.fmu.fmi2DoStep, self.controller.fmu.fmi2DoStep
        for i in range(steps):
            t = self.time
            self.to_engine.transfer()
            load[0] = self.load(t)
            set_real(engine, load_vr, 1, load)
            engine_step(engine, t, self.step, 1)
            controller_step(controller, t, self.step, 1)
            self.to_controller.transfer()
            self.n += 1
            if i % every == every - 1:
                rows.append([self.time] + [s.get(name) for s, name in refs])
        data = np.array(rows) if rows else np.zeros((0, len(record) + 1))
        out = {"time": data[:, 0]}
        for j, name in enumerate(record):
            out[name] = data[:, j + 1]
        return out

    def mean(self, name, cylinders=20):
        """Mean over the 20 cylinders of an engine per-cylinder variable, now."""
        return float(np.mean([self.engine.get(f"{name}[{k}]") for k in range(1, cylinders + 1)]))

    def free(self):
        self.engine.free()
        self.controller.free()


RAMP = 4.0
SETTLE = 16.0
AVERAGE = 4.0


def operating_point(engine, controller, load):
    """Mean figures at 1500 r/min with `load` x rated torque (ramped in over RAMP s), averaged
    over AVERAGE s after SETTLE s, with the governor and base map only (`strategy` = 0)."""
    pair = Pair(engine, controller, controller_values={"strategy": 0}, step=1e-3)
    pair.load = lambda t: load * RATED_TORQUE * min(t / RAMP, 1.0)
    try:
        pair.run(SETTLE)
        names = ["brake_power", "fuel_mass_flow", "air_mass_flow", "boost_pressure", "engine_speed"]
        names += [f"p_max[{k}]" for k in range(1, 21)] + [f"T_ex_gas[{k}]" for k in range(1, 21)]
        d = pair.run(AVERAGE, record=names, every=20)
    finally:
        pair.free()
    power = d["brake_power"].mean()
    fuel = d["fuel_mass_flow"].mean()
    return {
        "power": power,
        "speed": d["engine_speed"].mean(),
        "bsfc": fuel * 3.6e9 / power,
        "p_max": np.mean([d[f"p_max[{k}]"].mean() for k in range(1, 21)]) / 1e5,
        "t_ex": np.mean([d[f"T_ex_gas[{k}]"].mean() for k in range(1, 21)]) - 273.15,
        "boost": d["boost_pressure"].mean() / 1e5,
        "lambda": d["air_mass_flow"].mean() / (fuel * 14.5),
    }

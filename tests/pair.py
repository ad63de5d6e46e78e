"""A fixed-step co-simulation master for the engine and controller FMUs through fmpy: each
controller output that is an engine input, and each engine output that is a controller input,
is exchanged at every communication point (Jacobi: both step from the same values)."""

import math

import numpy as np

RPM = math.pi / 30.0
RATED_TORQUE = 22_920.0

TYPES = ("Real", "Integer", "Boolean")


def links(source, target, source_causality, target_causality):
    """Per type: value references in source and target of the variables named alike."""
    out = {t: ([], []) for t in TYPES}
    for v in source.md.modelVariables:
        w = target.vars.get(v.name)
        if v.causality == source_causality and w is not None and w.causality == target_causality:
            out[v.type][0].append(v.valueReference)
            out[v.type][1].append(w.valueReference)
    return out


def transfer(link, source, target):
    get = {"Real": source.fmu.getReal, "Integer": source.fmu.getInteger, "Boolean": source.fmu.getBoolean}
    put = {"Real": target.fmu.setReal, "Integer": target.fmu.setInteger, "Boolean": target.fmu.setBoolean}
    for t, (a, b) in link.items():
        if a:
            put[t](b, get[t](a))


class Pair:
    """Engine and controller slaves, initialized and coupled; `run` advances both and records."""

    def __init__(self, engine, controller, engine_values=None, controller_values=None, step=1e-3):
        self.engine = engine.slave(instance_name="engine")
        self.controller = controller.slave(instance_name="controller")
        self.step = step
        # time = segment start + n·h within a segment of constant step, never accumulated
        self.segment_start = 0.0
        self.n = 0
        self.to_engine = links(self.controller, self.engine, "output", "input")
        self.to_controller = links(self.engine, self.controller, "output", "input")
        self.load = lambda t: 0.0
        self.engine.start(values=engine_values or {})
        transfer(self.to_controller, self.engine, self.controller)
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
        load_vr = [self.engine.vr("load_torque")]
        for i in range(steps):
            t = self.time
            transfer(self.to_engine, self.controller, self.engine)
            self.engine.fmu.setReal(load_vr, [self.load(t)])
            self.engine.fmu.doStep(t, self.step)
            transfer(self.to_controller, self.engine, self.controller)
            self.controller.fmu.doStep(t, self.step)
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

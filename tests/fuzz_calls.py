"""A seeded random driver of FMI 2.0 call sequences against both packed FMUs through their C
interface (fmpy's FMU2Slave): random functions in random order with valid and invalid value
references, NaN, infinities, absurd magnitudes, wrong times and step sizes, saved, restored,
serialized and corrupted states, reset and terminate; every sequence ends with
fmi2FreeInstance. It fails (non-zero exit) on a crash of the process, on a status outside
fmi2OK..fmi2Fatal, or when a step reported OK left a non-finite output. Prints the number of
sequences and calls run.

`python tests/fuzz_calls.py --sequences N --seed S` (tests/test_robustness.py runs 300).
Inputs that once crashed are kept in REGRESSIONS and run first (none found so far)."""

import argparse
import math
import pathlib
import random
import sys

from fmpy.fmi1 import FMICallException

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))
from cuc_cosim import Unpacked  # noqa: E402

# (seed, sequence index) pairs that crashed a build once; run before the random ones
REGRESSIONS = []

VALUES = [0.0, 1.0, -1.0, 1e-4, 0.5, 300.0, 1e5, -1e5, 1e9, -1e300, 1e300, math.nan, math.inf, -math.inf, 5e-324]
STEPS = [1e-4, 1e-3, 1e-3, 0.01, 0.05, 0.0, -1e-3, math.nan, math.inf, 1.0]


class Sequence:
    def __init__(self, rng, unpacked):
        self.rng = rng
        self.md = unpacked.md
        self.slave = unpacked.slave(instance_name="fuzz")
        self.fmu = self.slave.fmu
        self.time = 0.0
        self.states = []
        self.serialized = []
        self.calls = 0
        by_type = {"Real": [], "Integer": [], "Boolean": []}
        for v in self.md.modelVariables:
            if v.type in by_type:
                by_type[v.type].append(v.valueReference)
        self.refs = by_type
        self.outputs = [v.valueReference for v in self.md.modelVariables if v.type == "Real" and v.causality in ("output", "local")]

    def vrs(self, kind):
        r = self.rng
        n = r.choice([0, 1, 1, 2, 5, 20])
        pool = self.refs[kind]
        return [r.choice(pool) if r.random() < 0.9 else r.choice([len(self.md.modelVariables), 10**6, 2**32 - 1]) for _ in range(n)]

    def value(self, kind):
        x = self.rng.choice(VALUES)
        if kind == "Real":
            return x
        if kind == "Integer":
            return int(x) if math.isfinite(x) and abs(x) < 2**31 else self.rng.choice([0, 1, 2, 3, -1, 2**31 - 1])
        return self.rng.random() < 0.5

    def call(self):
        r, fmu = self.rng, self.fmu
        action = r.choice(
            ["setup", "enter", "exit", "step", "step", "step", "step", "set", "set", "get", "save", "restore", "free_state", "serialize", "deserialize", "reset", "terminate"]
        )
        self.calls += 1
        if action == "setup":
            fmu.setupExperiment(startTime=r.choice([0.0, 0.0, 10.0, -5.0]), stopTime=r.choice([None, None, 1.0, 100.0]))
            self.time = 0.0
        elif action == "enter":
            fmu.enterInitializationMode()
        elif action == "exit":
            fmu.exitInitializationMode()
        elif action == "step":
            h = r.choice(STEPS)
            t = self.time if r.random() < 0.85 else r.choice([self.time + 1.0, -1.0, math.nan])
            fmu.doStep(t, h)
            self.time += h
            values = fmu.getReal(self.outputs)
            if not all(math.isfinite(x) for x in values):
                raise AssertionError(f"doStep({t}, {h}) returned OK with a non-finite output")
        elif action == "set":
            kind = r.choice(["Real", "Real", "Integer", "Boolean"])
            vrs = self.vrs(kind)
            getattr(fmu, f"set{kind}")(vrs, [self.value(kind) for _ in vrs])
        elif action == "get":
            kind = r.choice(["Real", "Integer", "Boolean"])
            getattr(fmu, f"get{kind}")(self.vrs(kind))
        elif action == "save":
            self.states.append(fmu.getFMUstate())
        elif action == "restore" and self.states:
            fmu.setFMUstate(r.choice(self.states))
        elif action == "free_state" and self.states:
            fmu.freeFMUstate(self.states.pop(r.randrange(len(self.states))))
        elif action == "serialize" and self.states:
            self.serialized.append(fmu.serializeFMUstate(r.choice(self.states)))
        elif action == "deserialize" and self.serialized:
            data = bytearray(r.choice(self.serialized))
            damage = r.choice(["none", "truncate", "flip", "garbage"])
            if damage == "truncate":
                data = data[: r.randrange(len(data))]
            elif damage == "flip" and data:
                i = r.randrange(len(data))
                data[i] ^= 1 << r.randrange(8)
            elif damage == "garbage":
                data = bytearray(r.randbytes(r.choice([0, 1, 16, 1000])))
            self.states.append(fmu.deSerializeFMUstate(bytes(data)))
        elif action == "reset":
            fmu.reset()
            self.time = 0.0
        elif action == "terminate":
            fmu.terminate()

    def run(self, length):
        for _ in range(length):
            try:
                self.call()
            except FMICallException as e:
                if e.status not in (1, 2, 3, 4):
                    raise AssertionError(f"status {e.status} is not an FMI 2.0 status")
        for state in self.states:
            try:
                self.fmu.freeFMUstate(state)
            except FMICallException:
                pass
        self.fmu.freeInstance()
        return self.calls


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--sequences", type=int, default=300)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--length", type=int, default=40)
    args = parser.parse_args()
    fmus = [Unpacked(str(ROOT / "dist" / "CHD622V20_Engine.fmu")), Unpacked(str(ROOT / "dist" / "CUC_Controller.fmu"))]
    cases = [(seed, index) for seed, index in REGRESSIONS] + [(args.seed, i) for i in range(args.sequences)]
    calls = 0
    try:
        for seed, index in cases:
            rng = random.Random(seed * 1_000_003 + index)
            unpacked = fmus[index % 2]
            print(f"sequence {seed}/{index} on {unpacked.md.modelName}", file=sys.stderr, flush=True)
            calls += Sequence(rng, unpacked).run(args.length)
    finally:
        for u in fmus:
            u.cleanup()
    print(f"{len(cases)} sequences, {calls} calls on both FMUs: crash-free")


if __name__ == "__main__":
    main()

"""The fmpy half of scripts/bench: the pair through fmpy's FMU2Slave (the cuc_cosim package), strategy 1,
rated load, 1 ms communication step, 10 s after settling; prints the median real-time factor of
the repeats and their lowest and highest."""

import pathlib
import statistics
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
from cuc_cosim import RATED_TORQUE, Pair, Unpacked


def once(engine, controller):
    pair = Pair(engine, controller, controller_values={"strategy": 1}, step=1e-3)
    pair.load = lambda t: RATED_TORQUE * min(t / 4.0, 1.0)
    try:
        pair.run(8.0)
        start = time.perf_counter()
        pair.run(10.0)
        return (time.perf_counter() - start) / 10.0
    finally:
        pair.free()


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    engine = Unpacked(str(ROOT / "dist" / "CHD622V20_Engine.fmu"))
    controller = Unpacked(str(ROOT / "dist" / "CUC_Controller.fmu"))
    try:
        runs = [once(engine, controller) for _ in range(repeats)]
        print(statistics.median(runs), min(runs), max(runs))
    finally:
        engine.cleanup()
        controller.cleanup()


if __name__ == "__main__":
    main()

"""The controller's strategies on the as-built default engine against the flow-spread-only one:
CV across cylinders of IMEP (and p_max, T_ex_gas) averaged over the last 10 s of a 90 s run at a
1 ms step (strategy 2 calibrates itself by cut-outs over the first 45 s), as
tests/test_uniformity.py measures it.

    .venv/bin/python scripts/as_built_cv.py [LOAD ...]      (default: 1.0)
"""

import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent

from cuc_cosim import Pair, Unpacked, metrics  # noqa: E402
from cuc_cosim.engines import FLOW_SPREAD_ONLY  # noqa: E402
from cuc_cosim.rating import RATED_TORQUE  # noqa: E402


def cvs(engine, controller, load, strategy, engine_values):
    pair = Pair(engine, controller, engine_values=engine_values, controller_values={"strategy": strategy}, step=1e-3)
    pair.load = lambda t: load * RATED_TORQUE * min(t / 4.0, 1.0)
    names = {key: [f"{key}[{k}]" for k in range(1, 21)] for key in ("imep", "p_max", "T_ex_gas", "T_ex")}
    try:
        pair.run(80.0)
        d = pair.run(10.0, record=[n for v in names.values() for n in v], every=5)
    finally:
        pair.free()
    out = {}
    for key, cols in names.items():
        out[key] = metrics.cv([d[c].mean() for c in cols])
    return out


def main():
    loads = [float(a) for a in sys.argv[1:]] or [1.0]
    engine, controller = Unpacked(str(ROOT / "dist" / "CHD622V20_Engine.fmu")), Unpacked(str(ROOT / "dist" / "CUC_Controller.fmu"))
    try:
        for load in loads:
            for label, values in (("as-built default", {}), ("flow-spread only", FLOW_SPREAD_ONLY)):
                for strategy in (0, 1, 2):
                    c = cvs(engine, controller, load, strategy, values)
                    print(f"load {load:.0%} {label:17s} strategy {strategy}: CV imep {c['imep']:.3%}  p_max {c['p_max']:.3%}"
                          f"  T_ex_gas {c['T_ex_gas']:.3%}  T_ex (read) {c['T_ex']:.3%}", flush=True)
    finally:
        engine.cleanup()
        controller.cleanup()


if __name__ == "__main__":
    main()

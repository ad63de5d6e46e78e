"""Strategy 1's speed stage reading the plant through fmpy on the packed FMUs: the half orders of
the crank speed (`speed_order`) carry the cylinders, not the speed ring's pitch errors.

The ring's teeth (0.02° per edge as built, about 1 % of tooth speed) repeat every revolution and
have no half orders of their own, but a reading that mixes them with the shaft's own
tooth-to-tooth steps lets them leak into the half orders, and every engine's ring is another:
that leak was most of the half orders' engine-to-engine spread, which the speed stage must take
as noise (docs/speed-stage.md)."""

import numpy as np

from cuc_cosim.calibration import BALANCED
from cuc_cosim import Pair
from cuc_cosim.rating import RATED_TORQUE

ORDERS = [f"speed_order[{i}]" for i in range(1, 11)]


def half_orders(engine, controller, seed, engine_values, load=0.75, seconds=34.0):
    """The balanced engine of `seed` open loop at `load`: the half orders of the analysis
    interval closed last (26..34 s)."""
    values = BALANCED | {"seed": seed} | engine_values
    pair = Pair(engine, controller, engine_values=values, controller_values={"strategy": 0}, step=1e-3)
    pair.load = lambda t: load * RATED_TORQUE * min(t / 4.0, 1.0)
    try:
        pair.run(seconds - 0.01)
        trace = pair.run(0.01, record=ORDERS, every=1)
    finally:
        pair.free()
    return np.array([trace[name][-1] for name in ORDERS])


def test_the_rings_pitch_errors_stay_out_of_the_half_orders(engine, controller):
    # the same engine (seed: cyclic variation, jitter) with its ring as built and ideal, at 75 %
    # load: measured 6.6 and 5.2e-6 rms on these seeds, against 4.2 and 1.1e-5 with the half
    # orders summed at the communication points' angles; the balanced engine's half orders are
    # 2.6e-3 (|y0|), a 1 % work pattern moves them by up to 5e-4
    moved = []
    for seed in (2, 3):
        as_built = half_orders(engine, controller, seed, {})
        ideal = half_orders(engine, controller, seed, {"tooth_pitch_error": 0.0})
        moved.append(np.sqrt(np.mean((as_built - ideal) ** 2)))
    assert np.mean(moved) < 1.2e-5, moved

"""`python -m cuc_cosim.demo`: the paper's experiments on the pair, through the native master
(default) or fmpy (`--fmpy`): start and idle (Figure 19a), load steps at rated speed (19b), a
dead injector under the exhaust-temperature strategy, and the strategy comparison at four loads
(Figures 20 and 21). Prints what a classification society would ask for and the CV table, and
writes the figures, OUT/cv_table.csv and OUT/report.md (OUT: --out, default out/). `--quick` runs
the comparison for 75 s instead of 90 s. The FMUs (--engine, --controller) and the scenario files
of the first three (--scenarios, the checkout's master/scenarios) are given; the native master is
--cuc-master, else $CUC_MASTER, else `cuc-master` on the PATH. scripts/demo gives the checkout's."""

import argparse
import json
import pathlib
import sys

from .. import locations, masters
from . import cv_table, figures, report, runs, speed_governing

SCENARIOS = ("start_and_idle", "load_steps", "dead_injector")


def arguments(argv):
    parser = argparse.ArgumentParser(prog="python -m cuc_cosim.demo", description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="run the strategy comparison for 75 s instead of 90 s")
    parser.add_argument("--fmpy", action="store_true", help="run through fmpy (python -m cuc_cosim) instead of cuc-master")
    parser.add_argument("--engine", help="path of the engine FMU")
    parser.add_argument("--controller", help="path of the controller FMU")
    parser.add_argument("--scenarios", help=f"folder of {', '.join(s + '.json' for s in SCENARIOS)}")
    parser.add_argument("--cuc-master", help=f"path of the native master (default: ${locations.MASTER_VARIABLE}, else the PATH)")
    parser.add_argument("--out", default="out", help="folder written (default: out)")
    return parser.parse_args(argv)


def main(argv=None):
    args = arguments(argv)
    master = "fmpy" if args.fmpy else "native"
    seconds = 75.0 if args.quick else 90.0
    out = pathlib.Path(args.out)
    try:
        engine = locations.fmu("engine", args.engine, "give --engine PATH")
        controller = locations.fmu("controller", args.controller, "give --controller PATH")
        if not args.scenarios:
            raise locations.NotFound("no scenario folder given: give --scenarios DIR (the checkout's master/scenarios)")
        scenarios = pathlib.Path(args.scenarios)
        jobs = [(json.loads((scenarios / f"{name}.json").read_text()), name) for name in SCENARIOS]
        command = masters.command(master, args.cuc_master)
    except (OSError, ValueError) as e:
        print(f"cuc_cosim.demo: {e}", file=sys.stderr)
        return 1
    jobs += cv_table.jobs(seconds)
    print(f"running {len(jobs)} scenarios through the {master} master ...", flush=True)
    try:
        recordings = runs.run_all(jobs, out, command, engine, controller)
    except masters.MasterError as e:
        print(f"cuc_cosim.demo: {e}", file=sys.stderr)
        return 1
    start = speed_governing.start_figures(recordings["start_and_idle"])
    steps = speed_governing.step_figures(recordings["load_steps"])
    dead = speed_governing.dead_injector_figures(recordings["dead_injector"])
    lines = speed_governing.society_lines(start, steps, dead)
    print("\n".join(lines))
    rows, means = cv_table.table_from(recordings, seconds)
    cv_table.write(rows, out / "cv_table.csv")
    written = {
        "19a": figures.start_and_idle(recordings["start_and_idle"], start, out / "fig19a_start_and_idle.png"),
        "19b": figures.load_steps(recordings["load_steps"], steps, out / "fig19b_load_steps.png"),
        "20": figures.cylinders_at_rated(means, out / "fig20_cylinders_at_rated_load.png"),
        "21": figures.cv_against_load(rows, out / "fig21_cv_against_load.png"),
    }
    settings = {"master": master, "quick": args.quick, "seconds": seconds, "scenarios": scenarios, "out": out}
    report.write(out / "report.md", settings, lines, rows, written)
    for path in list(written.values()) + [out / "report.md"]:
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""`python -m cuc_cosim SCENARIO.json`: runs a scenario of the native master through fmpy and
writes its CSV; progress on stderr; exit status 1 with the reason on a bad scenario or an FMU
error."""

import sys

from fmpy.fmi1 import FMICallException

from .scenario import ScenarioError, parse, run


def main(argv=None):
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 1:
        print("usage: python -m cuc_cosim SCENARIO.json", file=sys.stderr)
        return 2
    try:
        with open(args[0]) as f:
            scenario = parse(f.read())
        run(scenario)
    except (OSError, ScenarioError, FMICallException) as e:
        print(f"cuc_cosim: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""The demo's report (markdown): how it was run, the speed-governing figures, the CV table and
the four figures."""

import datetime
import subprocess

from ..rating import RATED_SPEED, RPM


def commit():
    """The short commit of the working directory's git checkout, or "unknown"."""
    try:
        done = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    except OSError:
        return "unknown"
    return done.stdout.strip() or "unknown"


def write(path, settings, lines, rows, figures):
    flags = f"{' --fmpy' if settings['master'] == 'fmpy' else ''}{' --quick' if settings['quick'] else ''}"
    out = ["# CHD622V20 / CUC co-simulation: the paper's experiments", ""]
    out += [
        f"Run {datetime.datetime.now().strftime('%Y-%m-%d %H:%M')} from commit `{commit()}` with the "
        f"{settings['master']} master (`python -m cuc_cosim.demo{flags}`). Communication step 1 ms; default injector "
        f"spread, TDC offsets and 1 % cyclic variation; warm start at {RATED_SPEED / RPM:.0f} r/min except the start "
        f"from rest. Scenario files: `{settings['scenarios']}/*.json`, the comparison's in `{settings['out']}/cv_*.json`.",
        "",
        "## Speed governing (classification-society figures)",
        "",
    ]
    out += [f"- {line}" for line in lines]
    out += ["", f"![start and idle]({figures['19a'].name})", "", f"![load steps]({figures['19b'].name})", ""]
    out += [
        "## Cylinder uniformity",
        "",
        f"Cross-cylinder CV of each cylinder's mean over the last 10 s of {settings['seconds']:.0f} s "
        "(strategy 0: governor and base map only; 1: exhaust temperature; 2: cylinder pressure).",
        "",
        "| load | strategy | CV IMEP | CV p_max | CV T_ex | IMEP vs open loop |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows:
        open_loop = next(o["cv_imep"] for o in rows if o["load"] == r["load"] and o["strategy"] == 0)
        change = f"{r['cv_imep'] / open_loop - 1:+.0%}" if r["strategy"] else ""
        out.append(f"| {r['load']} % | {r['strategy']} | {r['cv_imep']:.3%} | {r['cv_pmax']:.3%} | {r['cv_tex']:.3%} | {change} |")
    out += [
        "",
        f"![per-cylinder values at rated load]({figures['20'].name})",
        "",
        f"![CV against load]({figures['21'].name})",
        "",
        "The pressure loop's residual CV of IMEP (about 0.12 %) is close to the metric's noise floor: 1 % cyclic "
        "variation over the ~125 cycles of 10 s; its cut-out calibration takes the first 45 s. The spread of p_max falls little above 25 % load with either loop, "
        "because injectors that flow more inject at a higher rate (README, 'The controller').",
        "",
    ]
    path.write_text("\n".join(out))

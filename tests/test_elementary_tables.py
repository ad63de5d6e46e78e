"""The plant's ln/exp tables in engine-fmu/src/elementary.rs are what their generator,
scripts/elementary_tables.py, computes in 60-digit decimal arithmetic."""

import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent


def test_checked_in_tables_are_the_generated_ones():
    generated = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "elementary_tables.py")], capture_output=True, text=True, check=True
    ).stdout
    source = (ROOT / "engine-fmu" / "src" / "elementary.rs").read_text()
    assert generated.count("const ") == 4
    assert generated in source

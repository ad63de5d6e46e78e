"""Both FMUs are valid FMI 2.0 co-simulation FMUs for fmpy and for FMU Manipulation Toolbox."""

import pathlib
import subprocess
import sys
import zipfile

import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import CONTROLLER, ENGINE, require


@pytest.mark.parametrize("path", [ENGINE, CONTROLLER], ids=["engine", "controller"])
def test_fmpy_validation_finds_no_problem(path):
    assert validate_fmu(require(path)) == []


@pytest.mark.parametrize("path", [ENGINE, CONTROLLER], ids=["engine", "controller"])
def test_fmutool_reports_compliance(path):
    fmutool = pathlib.Path(sys.executable).with_name("fmutool")
    run = subprocess.run([str(fmutool), "-input", require(path), "-check"], capture_output=True, text=True)
    out = run.stdout + run.stderr
    assert run.returncode == 0, out
    assert "compliant with FMI-2.0" in out, out
    assert "No semantic error" in out, out


@pytest.mark.parametrize("path", [ENGINE, CONTROLLER], ids=["engine", "controller"])
def test_archive_layout(path):
    md = read_model_description(require(path))
    names = zipfile.ZipFile(path).namelist()
    assert "modelDescription.xml" in names
    assert f"binaries/linux64/{md.coSimulation.modelIdentifier}.so" in names
    assert "documentation/index.html" in names
    assert any(n.startswith("resources/") for n in names)


def test_interface_sizes_are_the_papers():
    engine = read_model_description(require(ENGINE))
    inputs = [v for v in engine.modelVariables if v.causality == "input"]
    outputs = [v for v in engine.modelVariables if v.causality == "output"]
    assert (len(inputs), len(outputs)) == (125, 56)
    controller = read_model_description(require(CONTROLLER))
    c_inputs = {v.name for v in controller.modelVariables if v.causality == "input"}
    c_outputs = {v.name for v in controller.modelVariables if v.causality == "output"}
    assert {v.name for v in outputs} <= c_inputs
    commanded = {v.name for v in inputs} - {"load_torque", "ambient_temperature", "coolant_temperature"}
    assert commanded <= c_outputs
    assert engine.defaultExperiment.stepSize == "0.0001" or float(engine.defaultExperiment.stepSize) == 1e-4


def test_units_and_display_units_are_declared():
    md = read_model_description(require(ENGINE))
    units = {u.name: u for u in md.unitDefinitions}
    assert units["K"].displayUnits[0].name == "degC"
    assert float(units["K"].displayUnits[0].offset) == -273.15
    assert units["rad/s"].displayUnits[0].name == "rpm"
    assert units["Pa"].displayUnits[0].name == "bar"
    t_ex = next(v for v in md.modelVariables if v.name == "T_ex[11]")
    assert t_ex.unit == "K" and "B1" in t_ex.description


@pytest.mark.parametrize("path", [ENGINE, CONTROLLER], ids=["engine", "controller"])
def test_simulate_fmu_runs_with_default_experiment(path):
    result = simulate_fmu(require(path), stop_time=0.05, output_interval=1e-3)
    assert abs(result["time"][-1] - 0.05) < 1e-12

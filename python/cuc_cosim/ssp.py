"""The pair's SSP (`dist/CUC_System.ssp`) in fmpy's `simulate_ssp`, which takes parameter values
only as an argument: its own parameter bindings (the default experiment's load, set point,
start request and temperatures) turned into that argument."""

from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd


def parameter_set(ssp_path, overrides=None):
    """The SSP's parameter bindings as one fmpy ParameterSet with `component.variable` names;
    `overrides` ({"engine.load_torque": 5000.0, ...}) replace or add values."""
    ssd = read_ssd(ssp_path)
    values = {}
    for component in ssd.system.elements:
        for binding in component.parameterBindings:
            for parameters in binding.parameterValues:
                for p in parameters.parameters:
                    values[f"{component.name}.{p.name}"] = (p.type, p.value)
    for name, value in (overrides or {}).items():
        kind = values.get(name, ("Real", None))[0]
        values[name] = (kind, value)
    # fmpy sets a Boolean to `value != 0.0`: give it numbers, not "true"/"false"
    out = ParameterSet(name="experiment")
    for name, (kind, value) in values.items():
        if kind == "Boolean" and isinstance(value, str):
            value = 1.0 if value.strip().lower() in ("true", "1") else 0.0
        out.parameters.append(Parameter(name=name, type=kind, value=value))
    return out


def simulate(ssp_path, stop_time, step_size=1e-3, overrides=None):
    """Runs the SSP with its default experiment's values (and `overrides`) in fmpy."""
    return simulate_ssp(ssp_path, stop_time=stop_time, step_size=step_size, parameter_set=parameter_set(ssp_path, overrides))

"""Engine parameter sets the tests and the demo name: the flow-spread-only engine the controller's
uniformity figures are measured on, and the ideal engine the as-built tests disturb one cylinder
at a time."""

from .metrics import CYLINDERS


def per_cylinder(name, value):
    return {f"{name}[{k}]": value for k in CYLINDERS}


# every as-built kind but the injector flow spread (and the cyclic variation) at its ideal value;
# the position effects along the banks stay, as on every engine of the type (the controller's
# calibrations of exhaust temperature and trapped charge are the type's, recorded with them)
FLOW_SPREAD_ONLY = {
    **per_cylinder("injector_delay", 0.0),
    **per_cylinder("nozzle_coking", 0.0),
    **per_cylinder("port_flow_deviation", 0.0),
    **per_cylinder("tdc_offset", 0.0),
    **per_cylinder("thermocouple_bias", 0.0),
    **per_cylinder("thermocouple_time_constant", 3.0),
    "thermocouple_emissivity": 0.0,
    "thermocouple_conduction": 0.0,
    "thermocouple_noise": 0.0,
    **per_cylinder("pressure_sensor_gain", 0.0),
    **per_cylinder("pressure_sensor_offset", 0.0),
    "pressure_sensor_noise": 0.0,
    "tooth_pitch_error": 0.0,
    "tooth_timing_jitter": 0.0,
}

# no cylinder differs from another: the flow-spread-only engine without its spread, its position
# effects and cyclic variation
IDEAL = {
    **FLOW_SPREAD_ONLY,
    **per_cylinder("injector_deviation", 0.0),
    "cyclic_variation": 0.0,
    "receiver_pressure_drop": 0.0,
    "manifold_pressure_rise": 0.0,
}

<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CUC_Controller" guid="{c0ced299-1aff-2664-b526-37597e5cf5d1}" description="Cylinder uniformity controller of the CHD622V20: governor, injection map, rail pressure, exhaust-temperature uniformity loop, misfire handling, cylinder-pressure baseline" version="0.1.0" generationTool="fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="CUC_Controller" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1.0" offset="-273.15"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="kg/h" factor="3600.0"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="mg" factor="1000000.0"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusError" description="Messages with status fmi2Error or fmi2Fatal (always reported)"/>
    <Category name="logCalls" description="Every FMI function call"/>
    <Category name="logAll" description="Everything"/>
    <Category name="logEvents" description="Controller events: start phases, sensor failures, misfires, alarms"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.0001"/>
  <ModelVariables>
    <ScalarVariable name="T_ex[1]" valueReference="0" description="Exhaust gas temperature at the exhaust port of cylinder A1, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[2]" valueReference="1" description="Exhaust gas temperature at the exhaust port of cylinder A2, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[3]" valueReference="2" description="Exhaust gas temperature at the exhaust port of cylinder A3, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[4]" valueReference="3" description="Exhaust gas temperature at the exhaust port of cylinder A4, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[5]" valueReference="4" description="Exhaust gas temperature at the exhaust port of cylinder A5, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[6]" valueReference="5" description="Exhaust gas temperature at the exhaust port of cylinder A6, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[7]" valueReference="6" description="Exhaust gas temperature at the exhaust port of cylinder A7, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[8]" valueReference="7" description="Exhaust gas temperature at the exhaust port of cylinder A8, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[9]" valueReference="8" description="Exhaust gas temperature at the exhaust port of cylinder A9, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[10]" valueReference="9" description="Exhaust gas temperature at the exhaust port of cylinder A10, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[11]" valueReference="10" description="Exhaust gas temperature at the exhaust port of cylinder B1, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[12]" valueReference="11" description="Exhaust gas temperature at the exhaust port of cylinder B2, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[13]" valueReference="12" description="Exhaust gas temperature at the exhaust port of cylinder B3, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[14]" valueReference="13" description="Exhaust gas temperature at the exhaust port of cylinder B4, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[15]" valueReference="14" description="Exhaust gas temperature at the exhaust port of cylinder B5, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[16]" valueReference="15" description="Exhaust gas temperature at the exhaust port of cylinder B6, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[17]" valueReference="16" description="Exhaust gas temperature at the exhaust port of cylinder B7, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[18]" valueReference="17" description="Exhaust gas temperature at the exhaust port of cylinder B8, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[19]" valueReference="18" description="Exhaust gas temperature at the exhaust port of cylinder B9, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="T_ex[20]" valueReference="19" description="Exhaust gas temperature at the exhaust port of cylinder B10, as its thermocouple reads it (sensor lag and range included)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[1]" valueReference="20" description="In-cylinder pressure of cylinder A1, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[2]" valueReference="21" description="In-cylinder pressure of cylinder A2, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[3]" valueReference="22" description="In-cylinder pressure of cylinder A3, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[4]" valueReference="23" description="In-cylinder pressure of cylinder A4, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[5]" valueReference="24" description="In-cylinder pressure of cylinder A5, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[6]" valueReference="25" description="In-cylinder pressure of cylinder A6, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[7]" valueReference="26" description="In-cylinder pressure of cylinder A7, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[8]" valueReference="27" description="In-cylinder pressure of cylinder A8, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[9]" valueReference="28" description="In-cylinder pressure of cylinder A9, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[10]" valueReference="29" description="In-cylinder pressure of cylinder A10, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[11]" valueReference="30" description="In-cylinder pressure of cylinder B1, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[12]" valueReference="31" description="In-cylinder pressure of cylinder B2, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[13]" valueReference="32" description="In-cylinder pressure of cylinder B3, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[14]" valueReference="33" description="In-cylinder pressure of cylinder B4, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[15]" valueReference="34" description="In-cylinder pressure of cylinder B5, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[16]" valueReference="35" description="In-cylinder pressure of cylinder B6, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[17]" valueReference="36" description="In-cylinder pressure of cylinder B7, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[18]" valueReference="37" description="In-cylinder pressure of cylinder B8, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[19]" valueReference="38" description="In-cylinder pressure of cylinder B9, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="p_cyl[20]" valueReference="39" description="In-cylinder pressure of cylinder B10, instantaneous (cylinder-pressure sensor)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="engine_speed" valueReference="40" description="Mean crankshaft speed over the last 720 deg CA" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="crank_speed" valueReference="41" description="Instantaneous crankshaft angular speed" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="crank_angle" valueReference="42" description="Crank angle in the cycle, 0 .. 4 pi, 0 = firing TDC of cylinder A1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="turbo_speed_A" valueReference="43" description="Turbocharger shaft speed, bank A" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="turbo_speed_B" valueReference="44" description="Turbocharger shaft speed, bank B" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost_pressure" valueReference="45" description="Charge-air pressure in the receiver after the intercooler (absolute)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="boost_temperature" valueReference="46" description="Charge-air temperature after the intercooler (T_s of equations 5-6)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="rail_pressure" valueReference="47" description="Common-rail fuel pressure (absolute)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_power" valueReference="48" description="Power delivered at the flywheel" causality="input" variability="continuous">
      <Real unit="W" displayUnit="kW" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_torque" valueReference="49" description="Torque delivered at the flywheel" causality="input" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="exhaust_pressure_A" valueReference="50" description="Exhaust manifold pressure before the turbine, bank A" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="exhaust_pressure_B" valueReference="51" description="Exhaust manifold pressure before the turbine, bank B" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="turbine_inlet_temperature_A" valueReference="52" description="Turbine inlet gas temperature, bank A" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="turbine_inlet_temperature_B" valueReference="53" description="Turbine inlet gas temperature, bank B" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_mass_flow" valueReference="54" description="Fuel injected, all cylinders" causality="input" variability="continuous">
      <Real unit="kg/s" displayUnit="kg/h" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="air_mass_flow" valueReference="55" description="Air flow through the compressors" causality="input" variability="continuous">
      <Real unit="kg/s" displayUnit="kg/h" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed_setpoint" valueReference="56" description="Engine speed demanded by the operator" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="220.0" start="157.07963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="start_request" valueReference="57" description="Operator&apos;s start request: true starts the engine and keeps it running" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[1]" valueReference="58" description="Start of the pilot injection of cylinder A1, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[2]" valueReference="59" description="Start of the pilot injection of cylinder A2, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[3]" valueReference="60" description="Start of the pilot injection of cylinder A3, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[4]" valueReference="61" description="Start of the pilot injection of cylinder A4, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[5]" valueReference="62" description="Start of the pilot injection of cylinder A5, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[6]" valueReference="63" description="Start of the pilot injection of cylinder A6, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[7]" valueReference="64" description="Start of the pilot injection of cylinder A7, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[8]" valueReference="65" description="Start of the pilot injection of cylinder A8, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[9]" valueReference="66" description="Start of the pilot injection of cylinder A9, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[10]" valueReference="67" description="Start of the pilot injection of cylinder A10, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[11]" valueReference="68" description="Start of the pilot injection of cylinder B1, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[12]" valueReference="69" description="Start of the pilot injection of cylinder B2, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[13]" valueReference="70" description="Start of the pilot injection of cylinder B3, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[14]" valueReference="71" description="Start of the pilot injection of cylinder B4, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[15]" valueReference="72" description="Start of the pilot injection of cylinder B5, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[16]" valueReference="73" description="Start of the pilot injection of cylinder B6, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[17]" valueReference="74" description="Start of the pilot injection of cylinder B7, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[18]" valueReference="75" description="Start of the pilot injection of cylinder B8, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[19]" valueReference="76" description="Start of the pilot injection of cylinder B9, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_soi[20]" valueReference="77" description="Start of the pilot injection of cylinder B10, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[1]" valueReference="78" description="Start of the main injection of cylinder A1, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[2]" valueReference="79" description="Start of the main injection of cylinder A2, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[3]" valueReference="80" description="Start of the main injection of cylinder A3, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[4]" valueReference="81" description="Start of the main injection of cylinder A4, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[5]" valueReference="82" description="Start of the main injection of cylinder A5, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[6]" valueReference="83" description="Start of the main injection of cylinder A6, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[7]" valueReference="84" description="Start of the main injection of cylinder A7, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[8]" valueReference="85" description="Start of the main injection of cylinder A8, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[9]" valueReference="86" description="Start of the main injection of cylinder A9, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[10]" valueReference="87" description="Start of the main injection of cylinder A10, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[11]" valueReference="88" description="Start of the main injection of cylinder B1, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[12]" valueReference="89" description="Start of the main injection of cylinder B2, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[13]" valueReference="90" description="Start of the main injection of cylinder B3, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[14]" valueReference="91" description="Start of the main injection of cylinder B4, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[15]" valueReference="92" description="Start of the main injection of cylinder B5, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[16]" valueReference="93" description="Start of the main injection of cylinder B6, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[17]" valueReference="94" description="Start of the main injection of cylinder B7, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[18]" valueReference="95" description="Start of the main injection of cylinder B8, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[19]" valueReference="96" description="Start of the main injection of cylinder B9, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="main_soi[20]" valueReference="97" description="Start of the main injection of cylinder B10, crank angle before its firing TDC" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[1]" valueReference="98" description="Start of the post injection of cylinder A1, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[2]" valueReference="99" description="Start of the post injection of cylinder A2, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[3]" valueReference="100" description="Start of the post injection of cylinder A3, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[4]" valueReference="101" description="Start of the post injection of cylinder A4, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[5]" valueReference="102" description="Start of the post injection of cylinder A5, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[6]" valueReference="103" description="Start of the post injection of cylinder A6, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[7]" valueReference="104" description="Start of the post injection of cylinder A7, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[8]" valueReference="105" description="Start of the post injection of cylinder A8, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[9]" valueReference="106" description="Start of the post injection of cylinder A9, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[10]" valueReference="107" description="Start of the post injection of cylinder A10, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[11]" valueReference="108" description="Start of the post injection of cylinder B1, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[12]" valueReference="109" description="Start of the post injection of cylinder B2, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[13]" valueReference="110" description="Start of the post injection of cylinder B3, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[14]" valueReference="111" description="Start of the post injection of cylinder B4, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[15]" valueReference="112" description="Start of the post injection of cylinder B5, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[16]" valueReference="113" description="Start of the post injection of cylinder B6, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[17]" valueReference="114" description="Start of the post injection of cylinder B7, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[18]" valueReference="115" description="Start of the post injection of cylinder B8, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[19]" valueReference="116" description="Start of the post injection of cylinder B9, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="post_soi[20]" valueReference="117" description="Start of the post injection of cylinder B10, crank angle before its firing TDC (negative: after TDC)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[1]" valueReference="118" description="Energizing time of the pilot injection of cylinder A1; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[2]" valueReference="119" description="Energizing time of the pilot injection of cylinder A2; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[3]" valueReference="120" description="Energizing time of the pilot injection of cylinder A3; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[4]" valueReference="121" description="Energizing time of the pilot injection of cylinder A4; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[5]" valueReference="122" description="Energizing time of the pilot injection of cylinder A5; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[6]" valueReference="123" description="Energizing time of the pilot injection of cylinder A6; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[7]" valueReference="124" description="Energizing time of the pilot injection of cylinder A7; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[8]" valueReference="125" description="Energizing time of the pilot injection of cylinder A8; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[9]" valueReference="126" description="Energizing time of the pilot injection of cylinder A9; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[10]" valueReference="127" description="Energizing time of the pilot injection of cylinder A10; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[11]" valueReference="128" description="Energizing time of the pilot injection of cylinder B1; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[12]" valueReference="129" description="Energizing time of the pilot injection of cylinder B2; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[13]" valueReference="130" description="Energizing time of the pilot injection of cylinder B3; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[14]" valueReference="131" description="Energizing time of the pilot injection of cylinder B4; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[15]" valueReference="132" description="Energizing time of the pilot injection of cylinder B5; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[16]" valueReference="133" description="Energizing time of the pilot injection of cylinder B6; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[17]" valueReference="134" description="Energizing time of the pilot injection of cylinder B7; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[18]" valueReference="135" description="Energizing time of the pilot injection of cylinder B8; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[19]" valueReference="136" description="Energizing time of the pilot injection of cylinder B9; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_duration[20]" valueReference="137" description="Energizing time of the pilot injection of cylinder B10; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[1]" valueReference="138" description="Energizing time of the main injection of cylinder A1; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[2]" valueReference="139" description="Energizing time of the main injection of cylinder A2; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[3]" valueReference="140" description="Energizing time of the main injection of cylinder A3; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[4]" valueReference="141" description="Energizing time of the main injection of cylinder A4; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[5]" valueReference="142" description="Energizing time of the main injection of cylinder A5; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[6]" valueReference="143" description="Energizing time of the main injection of cylinder A6; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[7]" valueReference="144" description="Energizing time of the main injection of cylinder A7; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[8]" valueReference="145" description="Energizing time of the main injection of cylinder A8; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[9]" valueReference="146" description="Energizing time of the main injection of cylinder A9; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[10]" valueReference="147" description="Energizing time of the main injection of cylinder A10; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[11]" valueReference="148" description="Energizing time of the main injection of cylinder B1; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[12]" valueReference="149" description="Energizing time of the main injection of cylinder B2; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[13]" valueReference="150" description="Energizing time of the main injection of cylinder B3; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[14]" valueReference="151" description="Energizing time of the main injection of cylinder B4; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[15]" valueReference="152" description="Energizing time of the main injection of cylinder B5; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[16]" valueReference="153" description="Energizing time of the main injection of cylinder B6; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[17]" valueReference="154" description="Energizing time of the main injection of cylinder B7; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[18]" valueReference="155" description="Energizing time of the main injection of cylinder B8; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[19]" valueReference="156" description="Energizing time of the main injection of cylinder B9; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="main_duration[20]" valueReference="157" description="Energizing time of the main injection of cylinder B10; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[1]" valueReference="158" description="Energizing time of the post injection of cylinder A1; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[2]" valueReference="159" description="Energizing time of the post injection of cylinder A2; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[3]" valueReference="160" description="Energizing time of the post injection of cylinder A3; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[4]" valueReference="161" description="Energizing time of the post injection of cylinder A4; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[5]" valueReference="162" description="Energizing time of the post injection of cylinder A5; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[6]" valueReference="163" description="Energizing time of the post injection of cylinder A6; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[7]" valueReference="164" description="Energizing time of the post injection of cylinder A7; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[8]" valueReference="165" description="Energizing time of the post injection of cylinder A8; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[9]" valueReference="166" description="Energizing time of the post injection of cylinder A9; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[10]" valueReference="167" description="Energizing time of the post injection of cylinder A10; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[11]" valueReference="168" description="Energizing time of the post injection of cylinder B1; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[12]" valueReference="169" description="Energizing time of the post injection of cylinder B2; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[13]" valueReference="170" description="Energizing time of the post injection of cylinder B3; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[14]" valueReference="171" description="Energizing time of the post injection of cylinder B4; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[15]" valueReference="172" description="Energizing time of the post injection of cylinder B5; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[16]" valueReference="173" description="Energizing time of the post injection of cylinder B6; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[17]" valueReference="174" description="Energizing time of the post injection of cylinder B7; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[18]" valueReference="175" description="Energizing time of the post injection of cylinder B8; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[19]" valueReference="176" description="Energizing time of the post injection of cylinder B9; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="post_duration[20]" valueReference="177" description="Energizing time of the post injection of cylinder B10; 0 = no injection" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="starter_on" valueReference="178" description="Starter motor engaged" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="rail_pump_command" valueReference="179" description="High-pressure pump metering command, 0 (closed) .. 1 (full delivery)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[1]" valueReference="180" description="Fuel compensation ratio of cylinder A1 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[2]" valueReference="181" description="Fuel compensation ratio of cylinder A2 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[3]" valueReference="182" description="Fuel compensation ratio of cylinder A3 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[4]" valueReference="183" description="Fuel compensation ratio of cylinder A4 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[5]" valueReference="184" description="Fuel compensation ratio of cylinder A5 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[6]" valueReference="185" description="Fuel compensation ratio of cylinder A6 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[7]" valueReference="186" description="Fuel compensation ratio of cylinder A7 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[8]" valueReference="187" description="Fuel compensation ratio of cylinder A8 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[9]" valueReference="188" description="Fuel compensation ratio of cylinder A9 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[10]" valueReference="189" description="Fuel compensation ratio of cylinder A10 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[11]" valueReference="190" description="Fuel compensation ratio of cylinder B1 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[12]" valueReference="191" description="Fuel compensation ratio of cylinder B2 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[13]" valueReference="192" description="Fuel compensation ratio of cylinder B3 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[14]" valueReference="193" description="Fuel compensation ratio of cylinder B4 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[15]" valueReference="194" description="Fuel compensation ratio of cylinder B5 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[16]" valueReference="195" description="Fuel compensation ratio of cylinder B6 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[17]" valueReference="196" description="Fuel compensation ratio of cylinder B7 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[18]" valueReference="197" description="Fuel compensation ratio of cylinder B8 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[19]" valueReference="198" description="Fuel compensation ratio of cylinder B9 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_ratio[20]" valueReference="199" description="Fuel compensation ratio of cylinder B10 on the base quantity (1 none, 0 cylinder shut off)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[1]" valueReference="200" description="Status of cylinder A1: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[2]" valueReference="201" description="Status of cylinder A2: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[3]" valueReference="202" description="Status of cylinder A3: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[4]" valueReference="203" description="Status of cylinder A4: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[5]" valueReference="204" description="Status of cylinder A5: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[6]" valueReference="205" description="Status of cylinder A6: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[7]" valueReference="206" description="Status of cylinder A7: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[8]" valueReference="207" description="Status of cylinder A8: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[9]" valueReference="208" description="Status of cylinder A9: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[10]" valueReference="209" description="Status of cylinder A10: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[11]" valueReference="210" description="Status of cylinder B1: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[12]" valueReference="211" description="Status of cylinder B2: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[13]" valueReference="212" description="Status of cylinder B3: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[14]" valueReference="213" description="Status of cylinder B4: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[15]" valueReference="214" description="Status of cylinder B5: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[16]" valueReference="215" description="Status of cylinder B6: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[17]" valueReference="216" description="Status of cylinder B7: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[18]" valueReference="217" description="Status of cylinder B8: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[19]" valueReference="218" description="Status of cylinder B9: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_status[20]" valueReference="219" description="Status of cylinder B10: 0 normal, 1 exhaust-temperature signal invalid (out of range, not used), 2 misfire (shielded), 3 exhaust temperature implausible against the cylinder&apos;s work as the crank speed sees it (weighted down)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="alarm" valueReference="220" description="More misfiring cylinders than the alarm limit" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="shutdown" valueReference="221" description="More misfiring cylinders than the shutdown limit: all injection stopped" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="speed_cv" valueReference="222" description="Non-uniformity of the cylinders&apos; work as the crank speed&apos;s half orders 0.5..4.5 see it over the last analysis interval: the coefficient of variation of the work pattern estimated from them, scaled to all 19 patterns (0 while the speed stage has no estimate)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="strategy" valueReference="223" description="Control strategy: 0 open loop (base map and governor), 1 exhaust temperature and instantaneous speed, 2 cylinder pressure" causality="parameter" variability="tunable">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="bore" valueReference="224" description="Cylinder bore, for IMEP from cylinder pressure" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.05" max="0.5" start="0.17"/>
    </ScalarVariable>
    <ScalarVariable name="stroke" valueReference="225" description="Piston stroke, for IMEP from cylinder pressure" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.05" max="0.6" start="0.215"/>
    </ScalarVariable>
    <ScalarVariable name="connecting_rod_ratio" valueReference="226" description="Crank radius over connecting-rod length, for IMEP from cylinder pressure" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.15" max="0.4" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_start_speed" valueReference="227" description="Cranking speed at which injection begins" causality="parameter" variability="tunable">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="100.0" start="15.707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="starter_release_speed" valueReference="228" description="Speed above which the starter is disengaged during the start" causality="parameter" variability="tunable">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="100.0" start="29.321531433504735"/>
    </ScalarVariable>
    <ScalarVariable name="idle_speed" valueReference="229" description="Idle speed; reaching it ends the start" causality="parameter" variability="tunable">
      <Real unit="rad/s" displayUnit="rpm" min="10.0" max="150.0" start="62.83185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="idle_hold_time" valueReference="230" description="Time the engine is held at idle after a start before it follows speed_setpoint" causality="parameter" variability="tunable">
      <Real unit="s" displayUnit="ms" min="0.0" max="3600.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed_ramp_rate" valueReference="231" description="Largest rate of change of the governor&apos;s speed reference" causality="parameter" variability="tunable">
      <Real unit="rad/s2" min="0.1" max="1000.0" start="10.471975511965976"/>
    </ScalarVariable>
    <ScalarVariable name="start_fuel" valueReference="232" description="Fuel per cylinder and cycle while starting" causality="parameter" variability="tunable">
      <Real unit="kg" displayUnit="mg" min="0.0" max="0.0015" start="0.00015"/>
    </ScalarVariable>
    <ScalarVariable name="governor_gain" valueReference="233" description="Governor proportional gain: fuel per cylinder and cycle per unit of relative speed error" causality="parameter" variability="tunable">
      <Real unit="kg" displayUnit="mg" min="0.0" max="0.1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="governor_integral_time" valueReference="234" description="Governor integral time" causality="parameter" variability="tunable">
      <Real unit="s" displayUnit="ms" min="0.001" max="100.0" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="governor_derivative_time" valueReference="235" description="Governor derivative time (on the measured speed)" causality="parameter" variability="tunable">
      <Real unit="s" displayUnit="ms" min="0.0" max="10.0" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="smoke_lambda" valueReference="236" description="Smallest air excess ratio the boost-pressure smoke limiter allows" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="1.0" max="5.0" start="1.35"/>
    </ScalarVariable>
    <ScalarVariable name="volumetric_efficiency" valueReference="237" description="Volumetric efficiency the smoke limiter assumes for the trapped air from boost pressure and temperature" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="0.3" max="1.2" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="full_load_speed[1]" valueReference="238" description="Torque curve: speed of breakpoint 1" causality="parameter" variability="tunable">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="250.0" start="62.83185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="full_load_speed[2]" valueReference="239" description="Torque curve: speed of breakpoint 2" causality="parameter" variability="tunable">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="250.0" start="104.71975511965977"/>
    </ScalarVariable>
    <ScalarVariable name="full_load_speed[3]" valueReference="240" description="Torque curve: speed of breakpoint 3" causality="parameter" variability="tunable">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="250.0" start="136.1356816555577"/>
    </ScalarVariable>
    <ScalarVariable name="full_load_speed[4]" valueReference="241" description="Torque curve: speed of breakpoint 4" causality="parameter" variability="tunable">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="250.0" start="157.07963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="full_load_speed[5]" valueReference="242" description="Torque curve: speed of breakpoint 5" causality="parameter" variability="tunable">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="250.0" start="188.49555921538757"/>
    </ScalarVariable>
    <ScalarVariable name="full_load_fuel[1]" valueReference="243" description="Torque curve: largest fuel per cylinder and cycle at breakpoint 1" causality="parameter" variability="tunable">
      <Real unit="kg" displayUnit="mg" min="0.0" max="0.0015" start="0.00045"/>
    </ScalarVariable>
    <ScalarVariable name="full_load_fuel[2]" valueReference="244" description="Torque curve: largest fuel per cylinder and cycle at breakpoint 2" causality="parameter" variability="tunable">
      <Real unit="kg" displayUnit="mg" min="0.0" max="0.0015" start="0.00075"/>
    </ScalarVariable>
    <ScalarVariable name="full_load_fuel[3]" valueReference="245" description="Torque curve: largest fuel per cylinder and cycle at breakpoint 3" causality="parameter" variability="tunable">
      <Real unit="kg" displayUnit="mg" min="0.0" max="0.0015" start="0.00088"/>
    </ScalarVariable>
    <ScalarVariable name="full_load_fuel[4]" valueReference="246" description="Torque curve: largest fuel per cylinder and cycle at breakpoint 4" causality="parameter" variability="tunable">
      <Real unit="kg" displayUnit="mg" min="0.0" max="0.0015" start="0.0009"/>
    </ScalarVariable>
    <ScalarVariable name="full_load_fuel[5]" valueReference="247" description="Torque curve: largest fuel per cylinder and cycle at breakpoint 5" causality="parameter" variability="tunable">
      <Real unit="kg" displayUnit="mg" min="0.0" max="0.0015" start="0.0008"/>
    </ScalarVariable>
    <ScalarVariable name="map_fuel[1]" valueReference="248" description="Injection map: fuel per cylinder and cycle at breakpoint 1" causality="parameter" variability="tunable">
      <Real unit="kg" displayUnit="mg" min="0.0" max="0.0015" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="map_fuel[2]" valueReference="249" description="Injection map: fuel per cylinder and cycle at breakpoint 2" causality="parameter" variability="tunable">
      <Real unit="kg" displayUnit="mg" min="0.0" max="0.0015" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="map_fuel[3]" valueReference="250" description="Injection map: fuel per cylinder and cycle at breakpoint 3" causality="parameter" variability="tunable">
      <Real unit="kg" displayUnit="mg" min="0.0" max="0.0015" start="0.00022"/>
    </ScalarVariable>
    <ScalarVariable name="map_fuel[4]" valueReference="251" description="Injection map: fuel per cylinder and cycle at breakpoint 4" causality="parameter" variability="tunable">
      <Real unit="kg" displayUnit="mg" min="0.0" max="0.0015" start="0.0004"/>
    </ScalarVariable>
    <ScalarVariable name="map_fuel[5]" valueReference="252" description="Injection map: fuel per cylinder and cycle at breakpoint 5" causality="parameter" variability="tunable">
      <Real unit="kg" displayUnit="mg" min="0.0" max="0.0015" start="0.00059"/>
    </ScalarVariable>
    <ScalarVariable name="map_fuel[6]" valueReference="253" description="Injection map: fuel per cylinder and cycle at breakpoint 6" causality="parameter" variability="tunable">
      <Real unit="kg" displayUnit="mg" min="0.0" max="0.0015" start="0.00079"/>
    </ScalarVariable>
    <ScalarVariable name="map_main_soi[1]" valueReference="254" description="Injection map: main start of injection before TDC at breakpoint 1" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="-0.5235987755982988" max="0.6981317007977318" start="0.06981317007977318"/>
    </ScalarVariable>
    <ScalarVariable name="map_main_soi[2]" valueReference="255" description="Injection map: main start of injection before TDC at breakpoint 2" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="-0.5235987755982988" max="0.6981317007977318" start="0.06981317007977318"/>
    </ScalarVariable>
    <ScalarVariable name="map_main_soi[3]" valueReference="256" description="Injection map: main start of injection before TDC at breakpoint 3" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="-0.5235987755982988" max="0.6981317007977318" start="0.03490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="map_main_soi[4]" valueReference="257" description="Injection map: main start of injection before TDC at breakpoint 4" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="-0.5235987755982988" max="0.6981317007977318" start="-0.06981317007977318"/>
    </ScalarVariable>
    <ScalarVariable name="map_main_soi[5]" valueReference="258" description="Injection map: main start of injection before TDC at breakpoint 5" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="-0.5235987755982988" max="0.6981317007977318" start="-0.017453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="map_main_soi[6]" valueReference="259" description="Injection map: main start of injection before TDC at breakpoint 6" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="-0.5235987755982988" max="0.6981317007977318" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="map_rail_pressure[1]" valueReference="260" description="Injection map: rail pressure set point at breakpoint 1" causality="parameter" variability="tunable">
      <Real unit="Pa" displayUnit="bar" min="10000000.0" max="250000000.0" start="80000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="map_rail_pressure[2]" valueReference="261" description="Injection map: rail pressure set point at breakpoint 2" causality="parameter" variability="tunable">
      <Real unit="Pa" displayUnit="bar" min="10000000.0" max="250000000.0" start="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="map_rail_pressure[3]" valueReference="262" description="Injection map: rail pressure set point at breakpoint 3" causality="parameter" variability="tunable">
      <Real unit="Pa" displayUnit="bar" min="10000000.0" max="250000000.0" start="140000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="map_rail_pressure[4]" valueReference="263" description="Injection map: rail pressure set point at breakpoint 4" causality="parameter" variability="tunable">
      <Real unit="Pa" displayUnit="bar" min="10000000.0" max="250000000.0" start="150000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="map_rail_pressure[5]" valueReference="264" description="Injection map: rail pressure set point at breakpoint 5" causality="parameter" variability="tunable">
      <Real unit="Pa" displayUnit="bar" min="10000000.0" max="250000000.0" start="190000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="map_rail_pressure[6]" valueReference="265" description="Injection map: rail pressure set point at breakpoint 6" causality="parameter" variability="tunable">
      <Real unit="Pa" displayUnit="bar" min="10000000.0" max="250000000.0" start="230000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_fuel" valueReference="266" description="Pilot injection quantity per cylinder and cycle" causality="parameter" variability="tunable">
      <Real unit="kg" displayUnit="mg" min="0.0" max="0.0002" start="2.5e-5"/>
    </ScalarVariable>
    <ScalarVariable name="pilot_advance" valueReference="267" description="Crank angle from the pilot&apos;s start of injection to the main&apos;s" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.0471975511965976" start="0.24434609527920614"/>
    </ScalarVariable>
    <ScalarVariable name="post_fuel" valueReference="268" description="Post injection quantity per cylinder and cycle" causality="parameter" variability="tunable">
      <Real unit="kg" displayUnit="mg" min="0.0" max="0.0002" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="post_delay" valueReference="269" description="Crank angle from the main&apos;s start of injection to the post&apos;s" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.5707963267948966" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="injector_nominal_flow" valueReference="270" description="Nominal injector characteristic, the injector data sheet&apos;s: needle-open flow at 1000 bar across the nozzle (flow grows with its square root)" causality="parameter" variability="tunable">
      <Real unit="kg/s" displayUnit="kg/h" min="0.01" max="2.0" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="injector_dead_time" valueReference="271" description="Nominal energizing time that lifts no needle" causality="parameter" variability="tunable">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.001" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="rail_gain" valueReference="272" description="Rail-pressure loop: pump command per unit of relative pressure error" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="0.0" max="100.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="rail_integral_time" valueReference="273" description="Rail-pressure loop integral time" causality="parameter" variability="tunable">
      <Real unit="s" displayUnit="ms" min="0.001" max="100.0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="speed_cv_band" valueReference="274" description="Band of speed_cv: non-uniformity beyond it starts the fuel compensation" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="0.0" max="10.0" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="speed_stage" valueReference="275" description="Strategy 1&apos;s instantaneous-speed stage: the cylinders&apos; work from the crank speed&apos;s half orders, fused with the exhaust temperatures (false: the exhaust-temperature loop alone)" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="work_cv_band" valueReference="276" description="Band of the cylinders&apos; work spread as strategy 1&apos;s speed stage and temperatures estimate it together: beyond it the fuel compensation starts even while speed_cv is within its band" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="0.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="thermocouple_plausibility_limit" valueReference="277" description="A thermocouple whose reading departs further than this from what its cylinder&apos;s work estimate implies, and without which the speed and temperatures are explained 100 times better, is reported (cylinder_status 3) and weighted down (an extra variance of 100 times this limit squared)" causality="parameter" variability="tunable">
      <Real unit="K" displayUnit="degC" min="1.0" max="500.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="work_per_fuel_ratio" valueReference="278" description="Relative work a cylinder gains per unit of fuel ratio, as strategy 1 takes it until its own steps have identified it from the crank speed: the marginal efficiency of a longer injection against the mean&apos;s (the added fuel burns last, at a lower expansion ratio)" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="0.3" max="1.5" start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="regulation_band" valueReference="279" description="Relative speed deviation from the governor&apos;s reference beyond which compensation is held off" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="0.0" max="1.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="exhaust_valid_delay" valueReference="280" description="Running time after the start (or a warm start) before exhaust temperatures are used" causality="parameter" variability="tunable">
      <Real unit="s" displayUnit="ms" min="0.0" max="3600.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_minimum" valueReference="281" description="Lowest plausible exhaust thermocouple reading" causality="parameter" variability="tunable">
      <Real unit="K" displayUnit="degC" min="0.0" max="2000.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_maximum" valueReference="282" description="Highest plausible exhaust thermocouple reading" causality="parameter" variability="tunable">
      <Real unit="K" displayUnit="degC" min="0.0" max="2000.0" start="1400.0"/>
    </ScalarVariable>
    <ScalarVariable name="misfire_temperature_drop" valueReference="283" description="A cylinder reading this much below the mean of the others is misfiring" causality="parameter" variability="tunable">
      <Real unit="K" displayUnit="degC" min="1.0" max="1000.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="misfire_alarm_limit" valueReference="284" description="More misfiring cylinders than this raise alarm" causality="parameter" variability="tunable">
      <Integer min="0" max="20" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="misfire_shutdown_limit" valueReference="285" description="More misfiring cylinders than this raise shutdown and stop all injection" causality="parameter" variability="tunable">
      <Integer min="0" max="20" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="compensation_interval" valueReference="286" description="Time between exhaust-temperature compensation steps (the thermocouples settle in between)" causality="parameter" variability="tunable">
      <Real unit="s" displayUnit="ms" min="0.1" max="3600.0" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="compensation_gain" valueReference="287" description="Fraction of the estimated fuel error corrected per compensation step" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="0.0" max="2.0" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="compensation_max_step" valueReference="288" description="Largest change of a fuel ratio per step" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="0.0" max="1.0" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="compensation_max_deviation" valueReference="289" description="Largest distance of a fuel ratio from 1" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="0.0" max="1.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="compensation_limit" valueReference="290" description="Compensation counter: steps without improving uniformity after which adjusting stops" causality="parameter" variability="tunable">
      <Integer min="0" max="10000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="temperature_fuel_sensitivity" valueReference="291" description="Relative exhaust temperature rise over the charge air per relative fuel change of one cylinder" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="0.05" max="10.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="temperature_dead_band" valueReference="292" description="Exhaust temperature deviation below which a cylinder is not compensated" causality="parameter" variability="tunable">
      <Real unit="K" displayUnit="degC" min="0.0" max="100.0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="compensation_temperature_offset[1]" valueReference="293" description="Exhaust temperature a compensated cylinder is to end below the mean per unit of fuel-ratio reduction, at map_fuel breakpoint 1: shortening an injection removes late-burning fuel, which heats the exhaust more per unit of work than an injector&apos;s flow error, so equal IMEP, not equal temperature, is the target" causality="parameter" variability="tunable">
      <Real unit="K" displayUnit="degC" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="compensation_temperature_offset[2]" valueReference="294" description="Exhaust temperature a compensated cylinder is to end below the mean per unit of fuel-ratio reduction, at map_fuel breakpoint 2: shortening an injection removes late-burning fuel, which heats the exhaust more per unit of work than an injector&apos;s flow error, so equal IMEP, not equal temperature, is the target" causality="parameter" variability="tunable">
      <Real unit="K" displayUnit="degC" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="compensation_temperature_offset[3]" valueReference="295" description="Exhaust temperature a compensated cylinder is to end below the mean per unit of fuel-ratio reduction, at map_fuel breakpoint 3: shortening an injection removes late-burning fuel, which heats the exhaust more per unit of work than an injector&apos;s flow error, so equal IMEP, not equal temperature, is the target" causality="parameter" variability="tunable">
      <Real unit="K" displayUnit="degC" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="compensation_temperature_offset[4]" valueReference="296" description="Exhaust temperature a compensated cylinder is to end below the mean per unit of fuel-ratio reduction, at map_fuel breakpoint 4: shortening an injection removes late-burning fuel, which heats the exhaust more per unit of work than an injector&apos;s flow error, so equal IMEP, not equal temperature, is the target" causality="parameter" variability="tunable">
      <Real unit="K" displayUnit="degC" start="80.0"/>
    </ScalarVariable>
    <ScalarVariable name="compensation_temperature_offset[5]" valueReference="297" description="Exhaust temperature a compensated cylinder is to end below the mean per unit of fuel-ratio reduction, at map_fuel breakpoint 5: shortening an injection removes late-burning fuel, which heats the exhaust more per unit of work than an injector&apos;s flow error, so equal IMEP, not equal temperature, is the target" causality="parameter" variability="tunable">
      <Real unit="K" displayUnit="degC" start="115.0"/>
    </ScalarVariable>
    <ScalarVariable name="compensation_temperature_offset[6]" valueReference="298" description="Exhaust temperature a compensated cylinder is to end below the mean per unit of fuel-ratio reduction, at map_fuel breakpoint 6: shortening an injection removes late-burning fuel, which heats the exhaust more per unit of work than an injector&apos;s flow error, so equal IMEP, not equal temperature, is the target" causality="parameter" variability="tunable">
      <Real unit="K" displayUnit="degC" start="165.0"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_interval" valueReference="299" description="Time between cylinder-pressure loop steps (IMEP averaged in between)" causality="parameter" variability="tunable">
      <Real unit="s" displayUnit="ms" min="0.01" max="3600.0" start="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain" valueReference="300" description="Fraction of each cylinder&apos;s relative IMEP deviation corrected per pressure-loop step" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="0.0" max="2.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_dead_band" valueReference="301" description="Relative IMEP deviation below which a cylinder is not compensated" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="0.0" max="1.0" start="0.0002"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_start_band" valueReference="302" description="CV of the IMEP readings at or below which the pressure loop, once calibrated, leaves the ratios and trims alone at quarter load and below: the readings&apos; own accuracy (their calibration and the ring&apos;s tooth errors, 0.09-0.13 % rms on uniform engines at 25 % load, where the type&apos;s own spread is least); two intervals in a row above it, or one above four times it, start the loop for good; between quarter and half load the band runs linearly to pressure_start_band_half_load (both 0: start at once)" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="0.0" max="1.0" start="0.003"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_compression_ratio" valueReference="303" description="Nominal compression ratio of the cylinder volume the pressure loop fits the compression polytrope on" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="5.0" max="30.0" start="15.0"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_peg_window" valueReference="304" description="Half width about BDC before compression in which each pressure sensor is pegged against boost_pressure" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="0.0" max="0.7853981633974483" start="0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_fit_start" valueReference="305" description="Start of the compression window of the polytropic TDC and gain fit, before TDC (after inlet closing)" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="0.17453292519943295" max="3.141592653589793" start="2.443460952792061"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_fit_end" valueReference="306" description="End of the compression window of the polytropic fit, before TDC (before the pilot injection)" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="1.5707963267948966" start="0.4363323129985824"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_timing_gain" valueReference="307" description="Fraction of each cylinder&apos;s CA50 deviation from the mean corrected per pressure-loop step by its injection-timing trim (0: no trims)" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="0.0" max="2.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_max_trim" valueReference="308" description="Largest injection-timing trim of a cylinder (all its pulses) the pressure loop applies" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="0.0" max="0.17453292519943295" start="0.03490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_phasing_scale" valueReference="309" description="Standard deviation of CA50 the pressure loop&apos;s uniformity measure counts as much as 1 % CV of IMEP" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="1.7453292519943296e-5" max="1.7453292519943295" start="0.017453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_condition_limit" valueReference="310" description="Largest condition number of a cylinder&apos;s scaled normal equations at which its polytropic fit is used" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="1.0" max="1000000000000000.0" start="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_correction" valueReference="311" description="Share of each cylinder&apos;s TDC shift from the compression fit (less the cylinders&apos; mean) the pressure loop corrects its IMEP and CA50 by" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="0.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_correction" valueReference="312" description="Share of each pressure sensor&apos;s relative gain error from the compression fit the pressure loop corrects its IMEP by" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="0.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_cut_cycles" valueReference="313" description="Motored cycles of each cylinder&apos;s cut-out (in turn, once the pressure loop starts, its fuel shared by the others), from which its TDC and sensor gain are fitted (0: from the firing compression stroke instead)" causality="parameter" variability="tunable">
      <Integer min="0" max="100" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_cut_spacing" valueReference="314" description="Time between the pressure loop&apos;s cylinder cut-outs (the exhaust thermocouples recover, so no misfire is flagged)" causality="parameter" variability="tunable">
      <Real unit="s" displayUnit="ms" min="0.0" max="3600.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_motored_window" valueReference="315" description="Half width about TDC of the window of the polytropic fit of a cut-out cylinder&apos;s motored cycles" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="0.17453292519943295" max="2.443460952792061" start="1.7453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_charge_pattern" valueReference="316" description="Refer the pressure sensors&apos; relative gains to the engine type&apos;s pattern of trapped pressure across the cylinders (ECU calibration by fuel demand, recorded on balanced engines); off: to the mean of the cylinders" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="task_period" valueReference="317" description="Period of the controller&apos;s base task, as an engine-control unit&apos;s 1 ms task: governor, injection map, rail control, exhaust-temperature analysis, misfire handling and compensation run at the first communication point at or after each period (at every point when the communication step is longer), while crank speed and angle are sampled at every communication point. 0: the task runs at every communication point" causality="parameter" variability="fixed">
      <Real unit="s" displayUnit="ms" min="0.0" max="0.1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_demand" valueReference="318" description="Fuel per cylinder and cycle demanded by the governor (before the ratios)" causality="local" variability="continuous">
      <Real unit="kg" displayUnit="mg"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order[1]" valueReference="319" description="The relative crank speed&apos;s half-order coefficients over the last analysis interval (tooth speed over its 720 deg mean, less 1, Fourier over the cycle&apos;s crank angle), component 1: 1 and 2 the cosine and sine part of order 0.5 per revolution, 3 and 4 of order 1.5, up to 9 and 10 of order 4.5" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order[2]" valueReference="320" description="The relative crank speed&apos;s half-order coefficients over the last analysis interval (tooth speed over its 720 deg mean, less 1, Fourier over the cycle&apos;s crank angle), component 2: 1 and 2 the cosine and sine part of order 0.5 per revolution, 3 and 4 of order 1.5, up to 9 and 10 of order 4.5" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order[3]" valueReference="321" description="The relative crank speed&apos;s half-order coefficients over the last analysis interval (tooth speed over its 720 deg mean, less 1, Fourier over the cycle&apos;s crank angle), component 3: 1 and 2 the cosine and sine part of order 0.5 per revolution, 3 and 4 of order 1.5, up to 9 and 10 of order 4.5" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order[4]" valueReference="322" description="The relative crank speed&apos;s half-order coefficients over the last analysis interval (tooth speed over its 720 deg mean, less 1, Fourier over the cycle&apos;s crank angle), component 4: 1 and 2 the cosine and sine part of order 0.5 per revolution, 3 and 4 of order 1.5, up to 9 and 10 of order 4.5" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order[5]" valueReference="323" description="The relative crank speed&apos;s half-order coefficients over the last analysis interval (tooth speed over its 720 deg mean, less 1, Fourier over the cycle&apos;s crank angle), component 5: 1 and 2 the cosine and sine part of order 0.5 per revolution, 3 and 4 of order 1.5, up to 9 and 10 of order 4.5" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order[6]" valueReference="324" description="The relative crank speed&apos;s half-order coefficients over the last analysis interval (tooth speed over its 720 deg mean, less 1, Fourier over the cycle&apos;s crank angle), component 6: 1 and 2 the cosine and sine part of order 0.5 per revolution, 3 and 4 of order 1.5, up to 9 and 10 of order 4.5" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order[7]" valueReference="325" description="The relative crank speed&apos;s half-order coefficients over the last analysis interval (tooth speed over its 720 deg mean, less 1, Fourier over the cycle&apos;s crank angle), component 7: 1 and 2 the cosine and sine part of order 0.5 per revolution, 3 and 4 of order 1.5, up to 9 and 10 of order 4.5" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order[8]" valueReference="326" description="The relative crank speed&apos;s half-order coefficients over the last analysis interval (tooth speed over its 720 deg mean, less 1, Fourier over the cycle&apos;s crank angle), component 8: 1 and 2 the cosine and sine part of order 0.5 per revolution, 3 and 4 of order 1.5, up to 9 and 10 of order 4.5" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order[9]" valueReference="327" description="The relative crank speed&apos;s half-order coefficients over the last analysis interval (tooth speed over its 720 deg mean, less 1, Fourier over the cycle&apos;s crank angle), component 9: 1 and 2 the cosine and sine part of order 0.5 per revolution, 3 and 4 of order 1.5, up to 9 and 10 of order 4.5" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order[10]" valueReference="328" description="The relative crank speed&apos;s half-order coefficients over the last analysis interval (tooth speed over its 720 deg mean, less 1, Fourier over the cycle&apos;s crank angle), component 10: 1 and 2 the cosine and sine part of order 0.5 per revolution, 3 and 4 of order 1.5, up to 9 and 10 of order 4.5" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order_error[1]" valueReference="329" description="Standard error of speed_order[1] from the spread of its 8-cycle block means" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order_error[2]" valueReference="330" description="Standard error of speed_order[2] from the spread of its 8-cycle block means" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order_error[3]" valueReference="331" description="Standard error of speed_order[3] from the spread of its 8-cycle block means" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order_error[4]" valueReference="332" description="Standard error of speed_order[4] from the spread of its 8-cycle block means" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order_error[5]" valueReference="333" description="Standard error of speed_order[5] from the spread of its 8-cycle block means" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order_error[6]" valueReference="334" description="Standard error of speed_order[6] from the spread of its 8-cycle block means" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order_error[7]" valueReference="335" description="Standard error of speed_order[7] from the spread of its 8-cycle block means" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order_error[8]" valueReference="336" description="Standard error of speed_order[8] from the spread of its 8-cycle block means" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order_error[9]" valueReference="337" description="Standard error of speed_order[9] from the spread of its 8-cycle block means" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_order_error[10]" valueReference="338" description="Standard error of speed_order[10] from the spread of its 8-cycle block means" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[1]" valueReference="339" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder A1 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[2]" valueReference="340" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder A2 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[3]" valueReference="341" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder A3 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[4]" valueReference="342" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder A4 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[5]" valueReference="343" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder A5 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[6]" valueReference="344" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder A6 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[7]" valueReference="345" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder A7 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[8]" valueReference="346" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder A8 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[9]" valueReference="347" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder A9 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[10]" valueReference="348" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder A10 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[11]" valueReference="349" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder B1 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[12]" valueReference="350" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder B2 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[13]" valueReference="351" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder B3 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[14]" valueReference="352" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder B4 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[15]" valueReference="353" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder B5 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[16]" valueReference="354" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder B6 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[17]" valueReference="355" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder B7 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[18]" valueReference="356" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder B8 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[19]" valueReference="357" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder B9 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="work_estimate[20]" valueReference="358" description="Strategy 1&apos;s estimate at its last step of the relative work excess of cylinder B10 (speed stage fused with the exhaust temperatures)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[1]" valueReference="359" description="The relative work excess of cylinder A1 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[2]" valueReference="360" description="The relative work excess of cylinder A2 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[3]" valueReference="361" description="The relative work excess of cylinder A3 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[4]" valueReference="362" description="The relative work excess of cylinder A4 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[5]" valueReference="363" description="The relative work excess of cylinder A5 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[6]" valueReference="364" description="The relative work excess of cylinder A6 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[7]" valueReference="365" description="The relative work excess of cylinder A7 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[8]" valueReference="366" description="The relative work excess of cylinder A8 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[9]" valueReference="367" description="The relative work excess of cylinder A9 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[10]" valueReference="368" description="The relative work excess of cylinder A10 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[11]" valueReference="369" description="The relative work excess of cylinder B1 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[12]" valueReference="370" description="The relative work excess of cylinder B2 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[13]" valueReference="371" description="The relative work excess of cylinder B3 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[14]" valueReference="372" description="The relative work excess of cylinder B4 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[15]" valueReference="373" description="The relative work excess of cylinder B5 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[16]" valueReference="374" description="The relative work excess of cylinder B6 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[17]" valueReference="375" description="The relative work excess of cylinder B7 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[18]" valueReference="376" description="The relative work excess of cylinder B8 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[19]" valueReference="377" description="The relative work excess of cylinder B9 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="speed_work_estimate[20]" valueReference="378" description="The relative work excess of cylinder B10 that the crank speed&apos;s half orders alone imply over the last analysis interval (their speed_cv)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[1]" valueReference="379" description="Strategy 2&apos;s estimate of the gain of cylinder A1&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[2]" valueReference="380" description="Strategy 2&apos;s estimate of the gain of cylinder A2&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[3]" valueReference="381" description="Strategy 2&apos;s estimate of the gain of cylinder A3&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[4]" valueReference="382" description="Strategy 2&apos;s estimate of the gain of cylinder A4&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[5]" valueReference="383" description="Strategy 2&apos;s estimate of the gain of cylinder A5&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[6]" valueReference="384" description="Strategy 2&apos;s estimate of the gain of cylinder A6&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[7]" valueReference="385" description="Strategy 2&apos;s estimate of the gain of cylinder A7&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[8]" valueReference="386" description="Strategy 2&apos;s estimate of the gain of cylinder A8&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[9]" valueReference="387" description="Strategy 2&apos;s estimate of the gain of cylinder A9&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[10]" valueReference="388" description="Strategy 2&apos;s estimate of the gain of cylinder A10&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[11]" valueReference="389" description="Strategy 2&apos;s estimate of the gain of cylinder B1&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[12]" valueReference="390" description="Strategy 2&apos;s estimate of the gain of cylinder B2&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[13]" valueReference="391" description="Strategy 2&apos;s estimate of the gain of cylinder B3&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[14]" valueReference="392" description="Strategy 2&apos;s estimate of the gain of cylinder B4&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[15]" valueReference="393" description="Strategy 2&apos;s estimate of the gain of cylinder B5&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[16]" valueReference="394" description="Strategy 2&apos;s estimate of the gain of cylinder B6&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[17]" valueReference="395" description="Strategy 2&apos;s estimate of the gain of cylinder B7&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[18]" valueReference="396" description="Strategy 2&apos;s estimate of the gain of cylinder B8&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[19]" valueReference="397" description="Strategy 2&apos;s estimate of the gain of cylinder B9&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_gain_estimate[20]" valueReference="398" description="Strategy 2&apos;s estimate of the gain of cylinder B10&apos;s pressure sensor relative to the mean of the sensors" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[1]" valueReference="399" description="Strategy 2&apos;s estimate of where cylinder A1&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[2]" valueReference="400" description="Strategy 2&apos;s estimate of where cylinder A2&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[3]" valueReference="401" description="Strategy 2&apos;s estimate of where cylinder A3&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[4]" valueReference="402" description="Strategy 2&apos;s estimate of where cylinder A4&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[5]" valueReference="403" description="Strategy 2&apos;s estimate of where cylinder A5&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[6]" valueReference="404" description="Strategy 2&apos;s estimate of where cylinder A6&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[7]" valueReference="405" description="Strategy 2&apos;s estimate of where cylinder A7&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[8]" valueReference="406" description="Strategy 2&apos;s estimate of where cylinder A8&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[9]" valueReference="407" description="Strategy 2&apos;s estimate of where cylinder A9&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[10]" valueReference="408" description="Strategy 2&apos;s estimate of where cylinder A10&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[11]" valueReference="409" description="Strategy 2&apos;s estimate of where cylinder B1&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[12]" valueReference="410" description="Strategy 2&apos;s estimate of where cylinder B2&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[13]" valueReference="411" description="Strategy 2&apos;s estimate of where cylinder B3&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[14]" valueReference="412" description="Strategy 2&apos;s estimate of where cylinder B4&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[15]" valueReference="413" description="Strategy 2&apos;s estimate of where cylinder B5&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[16]" valueReference="414" description="Strategy 2&apos;s estimate of where cylinder B6&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[17]" valueReference="415" description="Strategy 2&apos;s estimate of where cylinder B7&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[18]" valueReference="416" description="Strategy 2&apos;s estimate of where cylinder B8&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[19]" valueReference="417" description="Strategy 2&apos;s estimate of where cylinder B9&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_tdc_estimate[20]" valueReference="418" description="Strategy 2&apos;s estimate of where cylinder B10&apos;s TDC lies on its nominal crank angle, relative to the mean of the cylinders (positive: later)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[1]" valueReference="419" description="Strategy 2&apos;s IMEP of cylinder A1 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[2]" valueReference="420" description="Strategy 2&apos;s IMEP of cylinder A2 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[3]" valueReference="421" description="Strategy 2&apos;s IMEP of cylinder A3 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[4]" valueReference="422" description="Strategy 2&apos;s IMEP of cylinder A4 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[5]" valueReference="423" description="Strategy 2&apos;s IMEP of cylinder A5 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[6]" valueReference="424" description="Strategy 2&apos;s IMEP of cylinder A6 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[7]" valueReference="425" description="Strategy 2&apos;s IMEP of cylinder A7 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[8]" valueReference="426" description="Strategy 2&apos;s IMEP of cylinder A8 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[9]" valueReference="427" description="Strategy 2&apos;s IMEP of cylinder A9 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[10]" valueReference="428" description="Strategy 2&apos;s IMEP of cylinder A10 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[11]" valueReference="429" description="Strategy 2&apos;s IMEP of cylinder B1 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[12]" valueReference="430" description="Strategy 2&apos;s IMEP of cylinder B2 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[13]" valueReference="431" description="Strategy 2&apos;s IMEP of cylinder B3 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[14]" valueReference="432" description="Strategy 2&apos;s IMEP of cylinder B4 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[15]" valueReference="433" description="Strategy 2&apos;s IMEP of cylinder B5 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[16]" valueReference="434" description="Strategy 2&apos;s IMEP of cylinder B6 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[17]" valueReference="435" description="Strategy 2&apos;s IMEP of cylinder B7 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[18]" valueReference="436" description="Strategy 2&apos;s IMEP of cylinder B8 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[19]" valueReference="437" description="Strategy 2&apos;s IMEP of cylinder B9 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_imep_estimate[20]" valueReference="438" description="Strategy 2&apos;s IMEP of cylinder B10 over its last interval, from the pressure trace with its TDC and gain corrected" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="speed_significance" valueReference="439" description="How far the crank speed&apos;s half orders stood from a balanced engine&apos;s over the last analysis interval, against the noise of a balanced engine built to the tolerances: the whitened squared deviation per component (about 1 on such an engine)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_phasing_band" valueReference="440" description="Standard deviation of the CA50 readings at or below which the pressure loop&apos;s injection-timing trims wait for the IMEP readings to start the loop: the readings of uniform engines (0.04-0.14 deg, the type&apos;s own spread) against those of TDC errors (0.23-0.44 deg at 0.3 deg tolerance); two intervals in a row above it move the trims alone, the fuel ratios waiting for the start band (pressure_start_band, pressure_start_band_half_load; 0: the trims always wait)" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="0.0" max="0.17453292519943295" start="0.003490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_start_band_half_load" valueReference="441" description="pressure_start_band from half load up (the governor&apos;s fuel demand at or above the type&apos;s half-load demand): the readings&apos; errors there, 0.05-0.10 % rms on uniform engines, stay below the type&apos;s own spread (0.10-0.13 %), so a start on them costs a uniform engine little" causality="parameter" variability="tunable">
      <Real unit="1" displayUnit="%" min="0.0" max="1.0" start="0.002"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

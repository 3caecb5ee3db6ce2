<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PolePlacementController" instantiationToken="{3e1eb1b3-0b6e-4f95-fc79-c3cc0f9b3200}" description="Multivariable pole-placement controller for the 5-DOF seated body: relative displacement and absolute velocity feedback from seat actuators (Fx, Fz, My), gain designed at initialisation by modal placement (CONTROLLER.md)." author="seatvib developers" version="0.1.0" copyright="seatvib developers" license="MIT OR Apache-2.0" generationTool="seatvib 0.1.0" generationDateAndTime="2026-01-01T00:00:00Z" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="PolePlacementController" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="PolePlacementController" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
      <DisplayUnit name="mrad" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000.0"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="g" factor="0.10197162129779283"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/mm" factor="0.001"/>
    </Unit>
    <Unit name="N/rad">
      <BaseUnit kg="1" m="1" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m/m">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.s/rad">
      <BaseUnit kg="1" m="1" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/m">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="N.m/rad" unit="N.m/rad"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="N.m.s/rad" unit="N.m.s/rad"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="1/s" unit="1/s"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="m [mm]" unit="m" displayUnit="mm"/>
    <Float64Type name="rad [deg]" unit="rad" displayUnit="deg"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="N/rad" unit="N/rad"/>
    <Float64Type name="N.s/rad" unit="N.s/rad"/>
    <Float64Type name="N.m/m" unit="N.m/m"/>
    <Float64Type name="N.m.s/m" unit="N.m.s/m"/>
    <EnumerationType name="PoleMode">
      <Item name="rule" value="1" description="wn_i = pole_scale |lambda_i|, damping pole_damping (CONTROLLER.md section 3)"/>
      <Item name="explicit" value="2" description="the ten poles pole_re[i] + j pole_im[i]"/>
    </EnumerationType>
    <EnumerationType name="Placement">
      <Item name="modal" value="1" description="keep the body&apos;s damped mode shapes (CONTROLLER.md section 4; default)"/>
      <Item name="robust" value="2" description="best-conditioned eigenvectors, Tits-Yang class (for comparison)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls refused with fmi3Error or fmi3Fatal, and why"/>
    <Category name="logStatusWarning" description="Calls that returned fmi3Warning or fmi3Discard"/>
    <Category name="logEvents" description="State changes: initialisation, termination, reset, FMU state"/>
    <Category name="logAll" description="Everything, including every successful call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="m1" valueReference="0" description="Design model: Mass of body 1 (femur, pelvis, vertebra)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" start="45.05764875"/>
    <Float64 name="m2" valueReference="1" description="Design model: Mass of body 2 (head and neck)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" start="5.205"/>
    <Float64 name="m3" valueReference="2" description="Design model: Mass of element 3 (viscera)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" start="7.5"/>
    <Float64 name="J1" valueReference="3" description="Design model: Pitch inertia of body 1 about its centre of mass G1" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" start="2.2706212052457393"/>
    <Float64 name="J2" valueReference="4" description="Design model: Pitch inertia of body 2 about its centre of mass G2" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" start="0.02819428077999645"/>
    <Float64 name="d1x" valueReference="5" description="Design model: Forward offset of G1 from seat contact point P1 (body-1 axes)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.08131525880767079"/>
    <Float64 name="d1z" valueReference="6" description="Design model: Upward offset of G1 from seat contact point P1 (body-1 axes)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.2961589454403122"/>
    <Float64 name="nx" valueReference="7" description="Design model: Forward offset of neck pivot N from P1 (body-1 axes)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.02"/>
    <Float64 name="nz" valueReference="8" description="Design model: Upward offset of neck pivot N from P1 (body-1 axes)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.6932999999999999"/>
    <Float64 name="hx" valueReference="9" description="Design model: Forward offset of head centre G2 from neck pivot N (head axes)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.02"/>
    <Float64 name="hz" valueReference="10" description="Design model: Upward offset of head centre G2 from neck pivot N (head axes)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.12140142000000001"/>
    <Float64 name="vx" valueReference="11" description="Design model: Forward offset of viscera equilibrium point V from P1 (body-1 axes)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.06"/>
    <Float64 name="vz" valueReference="12" description="Design model: Upward offset of viscera equilibrium point V from P1 (body-1 axes)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.25"/>
    <Float64 name="ex" valueReference="13" description="Design model: Forward component of the unit viscera sliding axis (body-1 axes)" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="ez" valueReference="14" description="Design model: Upward component of the unit viscera sliding axis (body-1 axes)" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="kx" valueReference="15" description="Design model: Fore-aft seat spring stiffness between seat point O and P1" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" start="5500.0"/>
    <Float64 name="kz" valueReference="16" description="Design model: Vertical seat spring stiffness between seat point O and P1" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" start="90400.0"/>
    <Float64 name="ktheta" valueReference="17" description="Design model: Rotational seat spring stiffness between seat and body 1" causality="parameter" variability="fixed" initial="exact" declaredType="N.m/rad" start="737.0"/>
    <Float64 name="kh" valueReference="18" description="Design model: Rotational neck spring stiffness between body 1 and head" causality="parameter" variability="fixed" initial="exact" declaredType="N.m/rad" start="33.0"/>
    <Float64 name="kv" valueReference="19" description="Design model: Viscera spring stiffness along the viscera axis" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" start="17200.0"/>
    <Float64 name="cx" valueReference="20" description="Design model: Fore-aft seat damping (from an assumed damping ratio)" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" start="340.0"/>
    <Float64 name="cz" valueReference="21" description="Design model: Vertical seat damping (from the sourced damping ratio 0.475)" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" start="2170.0"/>
    <Float64 name="ctheta" valueReference="22" description="Design model: Rotational seat damping (from an assumed damping ratio)" causality="parameter" variability="fixed" initial="exact" declaredType="N.m.s/rad" start="43.5"/>
    <Float64 name="ch" valueReference="23" description="Design model: Rotational neck damping (from an assumed damping ratio)" causality="parameter" variability="fixed" initial="exact" declaredType="N.m.s/rad" start="1.02"/>
    <Float64 name="cv" valueReference="24" description="Design model: Viscera damping along the viscera axis (from an assumed damping ratio)" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" start="251.0"/>
    <Float64 name="g" valueReference="25" description="Design model: Gravitational acceleration" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" start="9.81"/>
    <Float64 name="pole_scale" valueReference="26" description="Pole rule: closed-loop natural frequency / open-loop |lambda_i|" causality="parameter" variability="fixed" initial="exact" min="0.0" start="1.2"/>
    <Float64 name="pole_damping" valueReference="27" description="Pole rule: closed-loop damping ratio" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.75"/>
    <Enumeration name="pole_mode" valueReference="28" description="How the closed-loop poles are chosen" causality="parameter" variability="fixed" initial="exact" declaredType="PoleMode" start="1"/>
    <Enumeration name="placement" valueReference="29" description="Eigenvector choice of the placement" causality="parameter" variability="fixed" initial="exact" declaredType="Placement" start="1"/>
    <Float64 name="pole_re" valueReference="125" description="10-element array of the FMI 2.0 scalars pole_re[1]..pole_re[10]; pole_re[1]: Explicit pole 1 (pole_mode = explicit): real part" causality="parameter" variability="fixed" initial="exact" declaredType="1/s" start="-5.35559322752925 -5.35559322752925 -14.373379795967118 -14.373379795967118 -21.507271727708392 -21.507271727708392 -35.0339298421694 -35.0339298421694 -48.206458123189364 -48.206458123189364">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="pole_im" valueReference="126" description="10-element array of the FMI 2.0 scalars pole_im[1]..pole_im[10]; pole_im[1]: Explicit pole 1: imaginary part" causality="parameter" variability="fixed" initial="exact" declaredType="1/s" start="4.7231892677547185 -4.7231892677547185 12.676129479869767 -12.676129479869767 18.967630790335626 -18.967630790335626 30.897021937221524 -30.897021937221524 42.514099927069516 -42.514099927069516">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="Fx_max" valueReference="50" description="Actuator limit: |Fx| is clipped to this value (tunable)" causality="parameter" variability="tunable" initial="exact" declaredType="N" min="0.0" start="1000000.0"/>
    <Float64 name="Fz_max" valueReference="51" description="Actuator limit: |Fz| is clipped to this value (tunable)" causality="parameter" variability="tunable" initial="exact" declaredType="N" min="0.0" start="1000000.0"/>
    <Float64 name="My_max" valueReference="52" description="Actuator limit: |My| is clipped to this value (tunable)" causality="parameter" variability="tunable" initial="exact" declaredType="N.m" min="0.0" start="1000000.0"/>
    <Boolean name="enabled" valueReference="53" description="Controller on (true) or off (false: zero output); tunable between steps" causality="parameter" variability="tunable" initial="exact" start="true"/>
    <Float64 name="x1" valueReference="54" description="Plant state x1 (wire from the plant&apos;s output x1)" causality="input" variability="continuous" declaredType="m [mm]" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="z1" valueReference="55" description="Plant state z1 (wire from the plant&apos;s output z1)" causality="input" variability="continuous" declaredType="m [mm]" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="theta1" valueReference="56" description="Plant state theta1 (wire from the plant&apos;s output theta1)" causality="input" variability="continuous" declaredType="rad [deg]" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="theta2" valueReference="57" description="Plant state theta2 (wire from the plant&apos;s output theta2)" causality="input" variability="continuous" declaredType="rad [deg]" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="s3" valueReference="58" description="Plant state s3 (wire from the plant&apos;s output s3)" causality="input" variability="continuous" declaredType="m [mm]" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="x1_dot" valueReference="59" description="Plant state x1_dot (wire from the plant&apos;s output x1_dot)" causality="input" variability="continuous" declaredType="m/s" min="-10000.0" max="10000.0" start="0.0"/>
    <Float64 name="z1_dot" valueReference="60" description="Plant state z1_dot (wire from the plant&apos;s output z1_dot)" causality="input" variability="continuous" declaredType="m/s" min="-10000.0" max="10000.0" start="0.0"/>
    <Float64 name="theta1_dot" valueReference="61" description="Plant state theta1_dot (wire from the plant&apos;s output theta1_dot)" causality="input" variability="continuous" declaredType="rad/s" min="-10000.0" max="10000.0" start="0.0"/>
    <Float64 name="theta2_dot" valueReference="62" description="Plant state theta2_dot (wire from the plant&apos;s output theta2_dot)" causality="input" variability="continuous" declaredType="rad/s" min="-10000.0" max="10000.0" start="0.0"/>
    <Float64 name="s3_dot" valueReference="63" description="Plant state s3_dot (wire from the plant&apos;s output s3_dot)" causality="input" variability="continuous" declaredType="m/s" min="-10000.0" max="10000.0" start="0.0"/>
    <Float64 name="seat_x" valueReference="64" description="Seat fore-and-aft displacement (the plant&apos;s input seat_x)" causality="input" variability="continuous" declaredType="m" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="seat_z" valueReference="65" description="Seat vertical displacement (the plant&apos;s input seat_z)" causality="input" variability="continuous" declaredType="m" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="seat_pitch" valueReference="66" description="Seat pitch (the plant&apos;s input seat_pitch)" causality="input" variability="continuous" declaredType="rad" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="Fx" valueReference="67" description="Fore-and-aft actuator force on body 1 (wire to the plant&apos;s input Fx)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="Fz" valueReference="68" description="Vertical actuator force on body 1 (wire to the plant&apos;s input Fz)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="My" valueReference="69" description="Pitch actuator moment on body 1 (wire to the plant&apos;s input My)" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Boolean name="Fx_saturated" valueReference="70" description="Fx is clipped at Fx_max" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="Fz_saturated" valueReference="71" description="Fz is clipped at Fz_max" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="My_saturated" valueReference="72" description="My is clipped at My_max" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="K[1,1]" valueReference="73" description="Designed gain: Fx per x1 (relative to the rigid seat motion)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N/m"/>
    <Float64 name="K[1,2]" valueReference="74" description="Designed gain: Fx per z1 (relative to the rigid seat motion)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N/m"/>
    <Float64 name="K[1,3]" valueReference="75" description="Designed gain: Fx per theta1 (relative to the rigid seat motion)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N/rad"/>
    <Float64 name="K[1,4]" valueReference="76" description="Designed gain: Fx per theta2 (relative to the rigid seat motion)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N/rad"/>
    <Float64 name="K[1,5]" valueReference="77" description="Designed gain: Fx per s3 (relative to the rigid seat motion)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N/m"/>
    <Float64 name="K[1,6]" valueReference="78" description="Designed gain: Fx per x1_dot (absolute)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.s/m"/>
    <Float64 name="K[1,7]" valueReference="79" description="Designed gain: Fx per z1_dot (absolute)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.s/m"/>
    <Float64 name="K[1,8]" valueReference="80" description="Designed gain: Fx per theta1_dot (absolute)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.s/rad"/>
    <Float64 name="K[1,9]" valueReference="81" description="Designed gain: Fx per theta2_dot (absolute)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.s/rad"/>
    <Float64 name="K[1,10]" valueReference="82" description="Designed gain: Fx per s3_dot (absolute)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.s/m"/>
    <Float64 name="K[2,1]" valueReference="83" description="Designed gain: Fz per x1 (relative to the rigid seat motion)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N/m"/>
    <Float64 name="K[2,2]" valueReference="84" description="Designed gain: Fz per z1 (relative to the rigid seat motion)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N/m"/>
    <Float64 name="K[2,3]" valueReference="85" description="Designed gain: Fz per theta1 (relative to the rigid seat motion)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N/rad"/>
    <Float64 name="K[2,4]" valueReference="86" description="Designed gain: Fz per theta2 (relative to the rigid seat motion)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N/rad"/>
    <Float64 name="K[2,5]" valueReference="87" description="Designed gain: Fz per s3 (relative to the rigid seat motion)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N/m"/>
    <Float64 name="K[2,6]" valueReference="88" description="Designed gain: Fz per x1_dot (absolute)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.s/m"/>
    <Float64 name="K[2,7]" valueReference="89" description="Designed gain: Fz per z1_dot (absolute)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.s/m"/>
    <Float64 name="K[2,8]" valueReference="90" description="Designed gain: Fz per theta1_dot (absolute)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.s/rad"/>
    <Float64 name="K[2,9]" valueReference="91" description="Designed gain: Fz per theta2_dot (absolute)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.s/rad"/>
    <Float64 name="K[2,10]" valueReference="92" description="Designed gain: Fz per s3_dot (absolute)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.s/m"/>
    <Float64 name="K[3,1]" valueReference="93" description="Designed gain: My per x1 (relative to the rigid seat motion)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.m/m"/>
    <Float64 name="K[3,2]" valueReference="94" description="Designed gain: My per z1 (relative to the rigid seat motion)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.m/m"/>
    <Float64 name="K[3,3]" valueReference="95" description="Designed gain: My per theta1 (relative to the rigid seat motion)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.m/rad"/>
    <Float64 name="K[3,4]" valueReference="96" description="Designed gain: My per theta2 (relative to the rigid seat motion)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.m/rad"/>
    <Float64 name="K[3,5]" valueReference="97" description="Designed gain: My per s3 (relative to the rigid seat motion)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.m/m"/>
    <Float64 name="K[3,6]" valueReference="98" description="Designed gain: My per x1_dot (absolute)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.m.s/m"/>
    <Float64 name="K[3,7]" valueReference="99" description="Designed gain: My per z1_dot (absolute)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.m.s/m"/>
    <Float64 name="K[3,8]" valueReference="100" description="Designed gain: My per theta1_dot (absolute)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.m.s/rad"/>
    <Float64 name="K[3,9]" valueReference="101" description="Designed gain: My per theta2_dot (absolute)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.m.s/rad"/>
    <Float64 name="K[3,10]" valueReference="102" description="Designed gain: My per s3_dot (absolute)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.m.s/m"/>
    <Float64 name="cl_pole_re" valueReference="127" description="10-element array of the FMI 2.0 scalars cl_pole_re[1]..cl_pole_re[10]; cl_pole_re[1]: Achieved closed-loop pole 1: real part" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="cl_pole_im" valueReference="128" description="10-element array of the FMI 2.0 scalars cl_pole_im[1]..cl_pole_im[10]; cl_pole_im[1]: Achieved closed-loop pole 1: imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="time" valueReference="123" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="event_indicators" valueReference="124" description="Event indicators of Model Exchange: an event is due where one changes sign" causality="local" variability="continuous" initial="calculated">
      <Dimension start="3"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="67" dependencies="54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="68" dependencies="54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="69" dependencies="54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="70" dependencies="54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="71" dependencies="54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="72" dependencies="54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="67" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="68" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="69" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="70" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="71" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="72" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="73" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="74" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="75" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="76" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="77" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="78" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="79" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="80" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="81" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="82" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="83" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="84" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="85" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="86" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="87" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="88" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="89" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="90" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="91" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="92" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="93" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="94" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="95" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="96" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="97" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="98" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="99" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="100" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="101" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="102" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="127" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="128" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 50 51 52 53 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <EventIndicator valueReference="124"/>
  </ModelStructure>
</fmiModelDescription>

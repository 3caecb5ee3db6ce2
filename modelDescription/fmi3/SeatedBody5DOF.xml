<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="SeatedBody5DOF" instantiationToken="{64449b96-806f-14ff-f47c-f8a53a011532}" description="5-DOF seated human body (femur/pelvis/vertebra, head, viscera) in the sagittal plane: seat motion and actuator loads in, body motion and seat loads out. Linearised about static equilibrium, exact zero-order-hold stepping." author="seatvib developers" version="0.1.0" copyright="seatvib developers" license="MIT OR Apache-2.0" generationTool="seatvib 0.1.0" generationDateAndTime="2026-01-01T00:00:00Z" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="SeatedBody5DOF" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="SeatedBody5DOF" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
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
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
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
    <Float64Type name="m [mm]" unit="m" displayUnit="mm"/>
    <Float64Type name="rad [deg]" unit="rad" displayUnit="deg"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="m/s2 [g]" unit="m/s2" displayUnit="g"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls refused with fmi3Error or fmi3Fatal, and why"/>
    <Category name="logStatusWarning" description="Calls that returned fmi3Warning or fmi3Discard"/>
    <Category name="logEvents" description="State changes: initialisation, termination, reset, FMU state"/>
    <Category name="logAll" description="Everything, including every successful call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="m1" valueReference="0" description="Mass of body 1 (femur, pelvis, vertebra)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" start="45.05764875"/>
    <Float64 name="m2" valueReference="1" description="Mass of body 2 (head and neck)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" start="5.205"/>
    <Float64 name="m3" valueReference="2" description="Mass of element 3 (viscera)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" start="7.5"/>
    <Float64 name="J1" valueReference="3" description="Pitch inertia of body 1 about its centre of mass G1" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" start="2.2706212052457393"/>
    <Float64 name="J2" valueReference="4" description="Pitch inertia of body 2 about its centre of mass G2" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" start="0.02819428077999645"/>
    <Float64 name="d1x" valueReference="5" description="Forward offset of G1 from seat contact point P1 (body-1 axes)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.08131525880767079"/>
    <Float64 name="d1z" valueReference="6" description="Upward offset of G1 from seat contact point P1 (body-1 axes)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.2961589454403122"/>
    <Float64 name="nx" valueReference="7" description="Forward offset of neck pivot N from P1 (body-1 axes)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.02"/>
    <Float64 name="nz" valueReference="8" description="Upward offset of neck pivot N from P1 (body-1 axes)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.6932999999999999"/>
    <Float64 name="hx" valueReference="9" description="Forward offset of head centre G2 from neck pivot N (head axes)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.02"/>
    <Float64 name="hz" valueReference="10" description="Upward offset of head centre G2 from neck pivot N (head axes)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.12140142000000001"/>
    <Float64 name="vx" valueReference="11" description="Forward offset of viscera equilibrium point V from P1 (body-1 axes)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.06"/>
    <Float64 name="vz" valueReference="12" description="Upward offset of viscera equilibrium point V from P1 (body-1 axes)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.25"/>
    <Float64 name="ex" valueReference="13" description="Forward component of the unit viscera sliding axis (body-1 axes)" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="ez" valueReference="14" description="Upward component of the unit viscera sliding axis (body-1 axes)" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="kx" valueReference="15" description="Fore-aft seat spring stiffness between seat point O and P1" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" start="5500.0"/>
    <Float64 name="kz" valueReference="16" description="Vertical seat spring stiffness between seat point O and P1" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" start="90400.0"/>
    <Float64 name="ktheta" valueReference="17" description="Rotational seat spring stiffness between seat and body 1" causality="parameter" variability="fixed" initial="exact" declaredType="N.m/rad" start="737.0"/>
    <Float64 name="kh" valueReference="18" description="Rotational neck spring stiffness between body 1 and head" causality="parameter" variability="fixed" initial="exact" declaredType="N.m/rad" start="33.0"/>
    <Float64 name="kv" valueReference="19" description="Viscera spring stiffness along the viscera axis" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" start="17200.0"/>
    <Float64 name="cx" valueReference="20" description="Fore-aft seat damping (from an assumed damping ratio)" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" start="340.0"/>
    <Float64 name="cz" valueReference="21" description="Vertical seat damping (from the sourced damping ratio 0.475)" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" start="2170.0"/>
    <Float64 name="ctheta" valueReference="22" description="Rotational seat damping (from an assumed damping ratio)" causality="parameter" variability="fixed" initial="exact" declaredType="N.m.s/rad" start="43.5"/>
    <Float64 name="ch" valueReference="23" description="Rotational neck damping (from an assumed damping ratio)" causality="parameter" variability="fixed" initial="exact" declaredType="N.m.s/rad" start="1.02"/>
    <Float64 name="cv" valueReference="24" description="Viscera damping along the viscera axis (from an assumed damping ratio)" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" start="251.0"/>
    <Float64 name="g" valueReference="25" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" start="9.81"/>
    <Float64 name="seat_x" valueReference="26" description="Seat fore-and-aft displacement at O (forward +)" causality="input" variability="continuous" declaredType="m [mm]" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="seat_z" valueReference="27" description="Seat vertical displacement at O (up +)" causality="input" variability="continuous" declaredType="m [mm]" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="seat_pitch" valueReference="28" description="Seat pitch about O (forward lean +)" causality="input" variability="continuous" declaredType="rad [deg]" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="seat_vx" valueReference="29" description="Seat fore-and-aft velocity (derivative of seat_x)" causality="input" variability="continuous" declaredType="m/s" min="-10000.0" max="10000.0" start="0.0"/>
    <Float64 name="seat_vz" valueReference="30" description="Seat vertical velocity (derivative of seat_z)" causality="input" variability="continuous" declaredType="m/s" min="-10000.0" max="10000.0" start="0.0"/>
    <Float64 name="seat_pitch_rate" valueReference="31" description="Seat pitch rate (derivative of seat_pitch)" causality="input" variability="continuous" declaredType="rad/s" min="-10000.0" max="10000.0" start="0.0"/>
    <Float64 name="Fx" valueReference="32" description="Actuator fore-and-aft force on body 1 at P1 (reaction on the seat)" causality="input" variability="continuous" declaredType="N" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Float64 name="Fz" valueReference="33" description="Actuator vertical force on body 1 at P1 (reaction on the seat)" causality="input" variability="continuous" declaredType="N" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Float64 name="My" valueReference="34" description="Actuator pitch moment on body 1 (reaction on the seat)" causality="input" variability="continuous" declaredType="N.m" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Float64 name="x1" valueReference="35" description="x1 fore-and-aft displacement of the seat contact point P1 (from static equilibrium)" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="z1" valueReference="36" description="z1 vertical displacement of P1 (from static equilibrium)" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="theta1" valueReference="37" description="theta1 pitch of body 1 (femur, pelvis, vertebra), forward + (from static equilibrium)" causality="output" variability="continuous" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="theta2" valueReference="38" description="theta2 pitch of the head and neck, forward + (from static equilibrium)" causality="output" variability="continuous" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="s3" valueReference="39" description="s3 viscera displacement along its axis in body 1 (from static equilibrium)" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="x1_dot" valueReference="40" description="Rate of fore-and-aft displacement of the seat contact point P1" causality="output" variability="continuous" initial="calculated" derivative="35" declaredType="m/s"/>
    <Float64 name="z1_dot" valueReference="41" description="Rate of vertical displacement of P1" causality="output" variability="continuous" initial="calculated" derivative="36" declaredType="m/s"/>
    <Float64 name="theta1_dot" valueReference="42" description="Rate of pitch of body 1 (femur, pelvis, vertebra), forward +" causality="output" variability="continuous" initial="calculated" derivative="37" declaredType="rad/s"/>
    <Float64 name="theta2_dot" valueReference="43" description="Rate of pitch of the head and neck, forward +" causality="output" variability="continuous" initial="calculated" derivative="38" declaredType="rad/s"/>
    <Float64 name="s3_dot" valueReference="44" description="Rate of viscera displacement along its axis in body 1" causality="output" variability="continuous" initial="calculated" derivative="39" declaredType="m/s"/>
    <Float64 name="x1_ddot" valueReference="45" description="Absolute acceleration of fore-and-aft displacement of the seat contact point P1" causality="output" variability="continuous" initial="calculated" derivative="40" declaredType="m/s2"/>
    <Float64 name="z1_ddot" valueReference="46" description="Absolute acceleration of vertical displacement of P1" causality="output" variability="continuous" initial="calculated" derivative="41" declaredType="m/s2"/>
    <Float64 name="theta1_ddot" valueReference="47" description="Absolute acceleration of pitch of body 1 (femur, pelvis, vertebra), forward +" causality="output" variability="continuous" initial="calculated" derivative="42" declaredType="rad/s2"/>
    <Float64 name="theta2_ddot" valueReference="48" description="Absolute acceleration of pitch of the head and neck, forward +" causality="output" variability="continuous" initial="calculated" derivative="43" declaredType="rad/s2"/>
    <Float64 name="s3_ddot" valueReference="49" description="Absolute acceleration of viscera displacement along its axis in body 1" causality="output" variability="continuous" initial="calculated" derivative="44" declaredType="m/s2"/>
    <Float64 name="head_ax" valueReference="50" description="Absolute fore-and-aft acceleration of the head point (linearised; G2 unless head_point_x, head_point_z move it)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2 [g]"/>
    <Float64 name="head_az" valueReference="51" description="Absolute vertical acceleration of the head point (linearised, without g; G2 unless head_point_x, head_point_z move it)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2 [g]"/>
    <Float64 name="seat_Fx" valueReference="52" description="Fore-and-aft force of the body on the seat at O: kx (x1-xs) + cx (x1&apos;-xs&apos;) - Fx" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="seat_Fz" valueReference="53" description="Vertical force of the body on the seat at O, dynamic part (without the weight m_t g): kz (z1-zs) + cz (z1&apos;-zs&apos;) - Fz" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="seat_My" valueReference="54" description="Pitch moment of the body on the seat about O, dynamic part: ktheta (theta1 - thetas) + ctheta (theta1&apos; - thetas&apos;) - My" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="head_point_x" valueReference="55" description="Forward offset of the head measurement point (head_ax, head_az) from the head centre G2 (head axes); 0 = G2" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.0"/>
    <Float64 name="head_point_z" valueReference="56" description="Upward offset of the head measurement point (head_ax, head_az) from the head centre G2 (head axes); 0 = G2" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.0"/>
    <Int32 name="seat_input" valueReference="57" description="Where the seat displacements come from: displacement_and_velocity (1, default): the inputs seat_x, seat_z, seat_pitch and their rates; velocity (2): only seat_vx, seat_vz, seat_pitch_rate, integrated by the plant exactly for velocities held over each step (the seat ramps within the step; the displacement inputs are ignored); for force/velocity (power-bond) vehicles. An Integer, not an Enumeration: libcosim 0.11 (OSP) drops FMI 2.0 Enumeration variables, and OSP is where power-bond vehicles live" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Float64 name="seat_x_integrated" valueReference="58" description="Integral of seat_vx from 0 at initialization (the seat displacement the body sees in seat_input = velocity; a state in Model Exchange)" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="seat_z_integrated" valueReference="59" description="Integral of seat_vz from 0 at initialization (the seat displacement the body sees in seat_input = velocity; a state in Model Exchange)" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="seat_pitch_integrated" valueReference="60" description="Integral of seat_pitch_rate from 0 at initialization (the seat displacement the body sees in seat_input = velocity; a state in Model Exchange)" causality="output" variability="continuous" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="seat_x_integrated_dot" valueReference="61" description="Derivative of seat_x_integrated: the input seat_vx" causality="local" variability="continuous" initial="calculated" derivative="58" declaredType="m/s"/>
    <Float64 name="seat_z_integrated_dot" valueReference="62" description="Derivative of seat_z_integrated: the input seat_vz" causality="local" variability="continuous" initial="calculated" derivative="59" declaredType="m/s"/>
    <Float64 name="seat_pitch_integrated_dot" valueReference="63" description="Derivative of seat_pitch_integrated: the input seat_pitch_rate" causality="local" variability="continuous" initial="calculated" derivative="60" declaredType="rad/s"/>
    <Float64 name="seated_mass" valueReference="64" description="Mass the seat supports: m1 + m2 + m3 (the whole model; no backrest or footrest carries any of it)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="kg"/>
    <Float64 name="static_seat_Fz" valueReference="65" description="Static vertical load of the body on the seat along +Z: -seated_mass g (the weight, pushing the seat down); seat_Fz is the dynamic part on top of it" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N"/>
    <Float64 name="static_seat_My" valueReference="66" description="Static pitch moment of the body on the seat about O (+Y, forward lean +): g (m1 d1x + m2 (nx + hx) + m3 vx); seat_My is the dynamic part on top of it" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.m"/>
    <Boolean name="seat_load_includes_static" valueReference="67" description="seat_load_on_vehicle_* include the static load (the occupant&apos;s weight and its moment: for a vehicle modelled about its equilibrium without the occupant); false (default): dynamic part only, like seat_Fx, seat_Fz, seat_My" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="seat_load_on_vehicle_x" valueReference="68" description="Fore-and-aft force the occupant applies to the seat structure, in the vehicle&apos;s frame (x forward, y right, z down): +seat_Fx (forward +), plus the static part (0)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="seat_load_on_vehicle_z_down" valueReference="69" description="Vertical force the occupant applies to the seat structure, in the vehicle&apos;s frame (positive down): -seat_Fz, plus seated_mass g when seat_load_includes_static; wire to a vehicle force input that is positive down (e.g. a power-bond chassis)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="seat_load_on_vehicle_My_nose_up" valueReference="70" description="Pitch moment the occupant applies to the seat structure about the vehicle&apos;s +y axis (right) in the vehicle&apos;s frame (z down; positive nose-up): -seat_My, minus static_seat_My when seat_load_includes_static" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="time" valueReference="71" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="35" dependencies="35" dependenciesKind="dependent"/>
    <Output valueReference="36" dependencies="36" dependenciesKind="dependent"/>
    <Output valueReference="37" dependencies="37" dependenciesKind="dependent"/>
    <Output valueReference="38" dependencies="38" dependenciesKind="dependent"/>
    <Output valueReference="39" dependencies="39" dependenciesKind="dependent"/>
    <Output valueReference="40" dependencies="40" dependenciesKind="dependent"/>
    <Output valueReference="41" dependencies="41" dependenciesKind="dependent"/>
    <Output valueReference="42" dependencies="42" dependenciesKind="dependent"/>
    <Output valueReference="43" dependencies="43" dependenciesKind="dependent"/>
    <Output valueReference="44" dependencies="44" dependenciesKind="dependent"/>
    <Output valueReference="45" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="46" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="47" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="48" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="49" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="50" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="51" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="52" dependencies="26 29 32 35 40 58" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="53" dependencies="27 30 33 36 41 59" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="54" dependencies="28 31 34 37 42 60" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="58" dependencies="58" dependenciesKind="dependent"/>
    <Output valueReference="59" dependencies="59" dependenciesKind="dependent"/>
    <Output valueReference="60" dependencies="60" dependenciesKind="dependent"/>
    <Output valueReference="68" dependencies="26 29 32 35 40 58" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="69" dependencies="27 30 33 36 41 59" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="70" dependencies="28 31 34 37 42 60" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="40" dependencies="40" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="41" dependencies="41" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="42" dependencies="42" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="43" dependencies="43" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="44" dependencies="44" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="45" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="46" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="47" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="48" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="49" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 58 59 60" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="61" dependencies="29" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="62" dependencies="30" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="63" dependencies="31" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="35" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="36" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="37" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="38" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="39" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="40" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="41" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="42" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="43" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="44" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="45" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="46" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="47" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="48" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="49" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="50" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="51" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="52" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 29 32 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="53" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 27 30 33 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="54" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 28 31 34 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="58" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="59" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="60" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="61" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 29 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="62" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 30 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="63" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 31 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="64" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="65" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="66" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="68" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 29 32 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="69" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 27 30 33 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="70" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 28 31 34 55 56 57 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>

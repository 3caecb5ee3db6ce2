<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HalfCarSeat" instantiationToken="{d4f41e2e-ec59-dc37-fa37-2ffac9f1249a}" description="Pitch-plane half car (body heave and pitch, front and rear axle on suspensions and tyres, the rear wheel seeing the front road wheelbase / speed later) with the seat at a point on the body, on a built-in road (ISO 8608 class A-H, sine, half-cosine bump or external inputs): the occupant&apos;s seat loads in, the seat motion out (seatvib seat port). Linear, exact stepping." author="seatvib developers" version="0.1.0" copyright="seatvib developers" license="MIT OR Apache-2.0" generationTool="seatvib 0.1.0" generationDateAndTime="2026-01-01T00:00:00Z" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="HalfCarSeat" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="HalfCarSeat" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="m [mm]" unit="m" displayUnit="mm"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="1/m" unit="1/m"/>
    <Float64Type name="Hz" unit="Hz"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="rad [deg]" unit="rad" displayUnit="deg"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="m/s2 [g]" unit="m/s2" displayUnit="g"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="m3" unit="m3"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="s [ms]" unit="s" displayUnit="ms"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <EnumerationType name="RoadMode">
      <Item name="iso8608" value="1" description="ISO 8608 random road of class road_class at speed, seed, band n_min..n_max"/>
      <Item name="sine" value="2" description="road_z = sine_amplitude sin(2 pi sine_frequency t) from t = 0"/>
      <Item name="bump" value="3" description="half-cosine bump of bump_height and bump_length at bump_position (m of road)"/>
      <Item name="external" value="4" description="road height from the input road_z"/>
    </EnumerationType>
    <EnumerationType name="RoadClass">
      <Item name="A" value="1" description="ISO 8608 class A, Gd(n0) = 16e-6 m3"/>
      <Item name="B" value="2" description="ISO 8608 class B, Gd(n0) = 64e-6 m3"/>
      <Item name="C" value="3" description="ISO 8608 class C, Gd(n0) = 256e-6 m3"/>
      <Item name="D" value="4" description="ISO 8608 class D, Gd(n0) = 1024e-6 m3"/>
      <Item name="E" value="5" description="ISO 8608 class E, Gd(n0) = 4096e-6 m3"/>
      <Item name="F" value="6" description="ISO 8608 class F, Gd(n0) = 16384e-6 m3"/>
      <Item name="G" value="7" description="ISO 8608 class G, Gd(n0) = 65536e-6 m3"/>
      <Item name="H" value="8" description="ISO 8608 class H, Gd(n0) = 262144e-6 m3"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls refused with fmi3Error or fmi3Fatal, and why"/>
    <Category name="logStatusWarning" description="Calls that returned fmi3Warning or fmi3Discard"/>
    <Category name="logEvents" description="State changes: initialisation, termination, reset, FMU state"/>
    <Category name="logAll" description="Everything, including every successful call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="30.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="body_mass" valueReference="0" description="Sprung body mass" causality="parameter" variability="fixed" initial="exact" declaredType="kg" start="1200.0"/>
    <Float64 name="body_pitch_inertia" valueReference="1" description="Body pitch inertia about the centre of gravity G" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" start="2160.0"/>
    <Float64 name="front_axle_to_cg" valueReference="2" description="Distance a from the front axle back to G" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" start="1.2"/>
    <Float64 name="rear_axle_to_cg" valueReference="3" description="Distance b from G back to the rear axle" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" start="1.5"/>
    <Float64 name="front_unsprung_mass" valueReference="4" description="Front axle unsprung mass (both wheels)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" start="80.0"/>
    <Float64 name="rear_unsprung_mass" valueReference="5" description="Rear axle unsprung mass (both wheels)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" start="80.0"/>
    <Float64 name="front_suspension_stiffness" valueReference="6" description="Front suspension spring (both wheels)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" start="40000.0"/>
    <Float64 name="front_suspension_damping" valueReference="7" description="Front suspension damper (both wheels)" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" start="3000.0"/>
    <Float64 name="rear_suspension_stiffness" valueReference="8" description="Rear suspension spring (both wheels)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" start="40000.0"/>
    <Float64 name="rear_suspension_damping" valueReference="9" description="Rear suspension damper (both wheels)" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" start="3000.0"/>
    <Float64 name="front_tyre_stiffness" valueReference="10" description="Front tyre vertical stiffness (both wheels, no tyre damping)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" start="400000.0"/>
    <Float64 name="rear_tyre_stiffness" valueReference="11" description="Rear tyre vertical stiffness (both wheels, no tyre damping)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" start="400000.0"/>
    <Float64 name="seat_ahead_of_cg" valueReference="12" description="Seat point O: distance ahead of G (negative: behind)" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" start="0.2"/>
    <Float64 name="seat_above_cg" valueReference="13" description="Seat point O: height above G (negative: below)" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" start="0.3"/>
    <Enumeration name="road_mode" valueReference="14" description="Road source: iso8608, sine, bump or external (input road_z)" causality="parameter" variability="fixed" initial="exact" declaredType="RoadMode" start="1"/>
    <Enumeration name="road_class" valueReference="15" description="ISO 8608 road class A..H: Gd(n0) = 16e-6 * 4^(class index) m3" causality="parameter" variability="fixed" initial="exact" declaredType="RoadClass" start="3"/>
    <Float64 name="speed" valueReference="16" description="Vehicle speed: road distance = speed * time (&gt; 0 in iso8608 and bump modes)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" start="20.0"/>
    <Int32 name="seed" valueReference="17" description="Seed of the ISO 8608 profile (SplitMix64): same seed, same road" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="n_min" valueReference="18" description="Lowest spatial frequency of the ISO 8608 profile, cycles/m" causality="parameter" variability="fixed" initial="exact" declaredType="1/m" start="0.011"/>
    <Float64 name="n_max" valueReference="19" description="Highest spatial frequency of the ISO 8608 profile, cycles/m" causality="parameter" variability="fixed" initial="exact" declaredType="1/m" start="2.83"/>
    <Int32 name="road_lines_per_octave" valueReference="20" description="Cosine lines per octave of the ISO 8608 profile (cost: one cosine per line and wheel per step)" causality="parameter" variability="fixed" initial="exact" start="32"/>
    <Float64 name="road_fade_in_length" valueReference="21" description="The ISO 8608 profile fades in from 0 over this road length (raised cosine), so the vehicle starts in equilibrium; 0: no fade" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" start="10.0"/>
    <Float64 name="sine_amplitude" valueReference="22" description="Sine mode: road height amplitude" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" start="0.01"/>
    <Float64 name="sine_frequency" valueReference="23" description="Sine mode: temporal frequency at the wheel" causality="parameter" variability="fixed" initial="exact" declaredType="Hz" start="1.0"/>
    <Float64 name="bump_height" valueReference="24" description="Bump mode: height of the half-cosine bump" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" start="0.05"/>
    <Float64 name="bump_length" valueReference="25" description="Bump mode: length of the bump along the road" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" start="1.0"/>
    <Float64 name="bump_position" valueReference="26" description="Bump mode: road distance from the front wheel&apos;s start to the bump&apos;s start" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" start="10.0"/>
    <Float64 name="seat_Fx" valueReference="27" description="Occupant&apos;s dynamic fore-and-aft load on the seat along +X (plant output seat_Fx); acts on the body at the seat point (through its moment: the body has no fore-and-aft freedom)" causality="input" variability="continuous" declaredType="N" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Float64 name="seat_Fz" valueReference="28" description="Occupant&apos;s dynamic vertical load on the seat along +Z (plant output seat_Fz); acts on the body at the seat point" causality="input" variability="continuous" declaredType="N" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Float64 name="seat_My" valueReference="29" description="Occupant&apos;s dynamic pitch moment on the seat about +Y (plant output seat_My); acts on the body" causality="input" variability="continuous" declaredType="N.m" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Float64 name="road_z" valueReference="30" description="External mode: road height under the front wheel (held over each step)" causality="input" variability="continuous" declaredType="m [mm]" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="road_z_rear_input" valueReference="31" description="External mode: road height under the rear wheel (held over each step; feed it the front road delayed by wheelbase / speed for a single track)" causality="input" variability="continuous" declaredType="m [mm]" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="seat_x" valueReference="32" description="Seat fore-and-aft displacement (forward +): seat_above_cg * body_pitch" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="seat_z" valueReference="33" description="Seat vertical displacement (up +): body_z - seat_ahead_of_cg * body_pitch" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="seat_pitch" valueReference="34" description="Seat pitch (forward lean +): body_pitch" causality="output" variability="continuous" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="seat_vx" valueReference="35" description="Seat fore-and-aft velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="seat_vz" valueReference="36" description="Seat vertical velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="seat_pitch_rate" valueReference="37" description="Seat pitch rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="seat_ax" valueReference="38" description="Absolute seat fore-and-aft acceleration (linearised)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2 [g]"/>
    <Float64 name="seat_az" valueReference="39" description="Absolute seat vertical acceleration (without g)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2 [g]"/>
    <Float64 name="seat_pitch_acc" valueReference="40" description="Seat pitch acceleration" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="road_z_front" valueReference="41" description="Road height under the front wheel (generated, or road_z in external mode)" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="road_z_rear" valueReference="42" description="Road height under the rear wheel (the front road wheelbase / speed earlier, or road_z_rear_input in external mode)" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="body_z" valueReference="43" description="Body heave at the centre of gravity (up +)" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="body_pitch" valueReference="44" description="Body pitch (forward lean, nose down +)" causality="output" variability="continuous" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="front_unsprung_z" valueReference="45" description="Front axle vertical displacement" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="rear_unsprung_z" valueReference="46" description="Rear axle vertical displacement" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="front_suspension_deflection" valueReference="47" description="Front suspension deflection body_z - a body_pitch - front_unsprung_z (extension +)" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="rear_suspension_deflection" valueReference="48" description="Rear suspension deflection body_z + b body_pitch - rear_unsprung_z (extension +)" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="road_Gd_n0" valueReference="49" description="ISO 8608 Gd(n0) of road_class at n0 = 0.1 cycles/m" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="m3"/>
    <Float64 name="road_rms" valueReference="50" description="Standard deviation of the ISO 8608 road of road_class over n_min..n_max" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="wheelbase" valueReference="51" description="Wheelbase front_axle_to_cg + rear_axle_to_cg" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="m"/>
    <Float64 name="rear_wheel_delay" valueReference="52" description="Delay of the rear wheel&apos;s road behind the front wheel&apos;s: wheelbase / speed (0 in external mode with speed &lt;= 0)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="s [ms]"/>
    <Float64 name="body_vz" valueReference="53" description="Body heave velocity at the centre of gravity (a continuous state in Model Exchange)" causality="local" variability="continuous" initial="calculated" derivative="43" declaredType="m/s"/>
    <Float64 name="body_pitch_rate" valueReference="54" description="Body pitch rate (a continuous state in Model Exchange)" causality="local" variability="continuous" initial="calculated" derivative="44" declaredType="rad/s"/>
    <Float64 name="front_unsprung_vz" valueReference="55" description="Front axle vertical velocity (a continuous state in Model Exchange)" causality="local" variability="continuous" initial="calculated" derivative="45" declaredType="m/s"/>
    <Float64 name="rear_unsprung_vz" valueReference="56" description="Rear axle vertical velocity (a continuous state in Model Exchange)" causality="local" variability="continuous" initial="calculated" derivative="46" declaredType="m/s"/>
    <Float64 name="body_az" valueReference="57" description="Absolute body heave acceleration at the centre of gravity (the derivative of body_vz)" causality="local" variability="continuous" initial="calculated" derivative="53" declaredType="m/s2"/>
    <Float64 name="body_pitch_acc" valueReference="58" description="Body pitch acceleration (the derivative of body_pitch_rate)" causality="local" variability="continuous" initial="calculated" derivative="54" declaredType="rad/s2"/>
    <Float64 name="front_unsprung_az" valueReference="59" description="Absolute front axle vertical acceleration (the derivative of front_unsprung_vz)" causality="local" variability="continuous" initial="calculated" derivative="55" declaredType="m/s2"/>
    <Float64 name="rear_unsprung_az" valueReference="60" description="Absolute rear axle vertical acceleration (the derivative of rear_unsprung_vz)" causality="local" variability="continuous" initial="calculated" derivative="56" declaredType="m/s2"/>
    <Float64 name="time" valueReference="61" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="32" dependencies="44" dependenciesKind="dependent"/>
    <Output valueReference="33" dependencies="43 44" dependenciesKind="dependent dependent"/>
    <Output valueReference="34" dependencies="44" dependenciesKind="dependent"/>
    <Output valueReference="35" dependencies="54" dependenciesKind="dependent"/>
    <Output valueReference="36" dependencies="53 54" dependenciesKind="dependent dependent"/>
    <Output valueReference="37" dependencies="54" dependenciesKind="dependent"/>
    <Output valueReference="38" dependencies="27 28 29 43 44 45 46 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="39" dependencies="27 28 29 43 44 45 46 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="40" dependencies="27 28 29 43 44 45 46 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="41" dependencies="30" dependenciesKind="dependent"/>
    <Output valueReference="42" dependencies="31" dependenciesKind="dependent"/>
    <Output valueReference="43" dependencies="43" dependenciesKind="dependent"/>
    <Output valueReference="44" dependencies="44" dependenciesKind="dependent"/>
    <Output valueReference="45" dependencies="45" dependenciesKind="dependent"/>
    <Output valueReference="46" dependencies="46" dependenciesKind="dependent"/>
    <Output valueReference="47" dependencies="43 44 45" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="48" dependencies="43 44 46" dependenciesKind="dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="53" dependencies="53" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="54" dependencies="54" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="55" dependencies="55" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="56" dependencies="56" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="57" dependencies="28 43 44 45 46 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="58" dependencies="27 28 29 43 44 45 46 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="59" dependencies="30 43 44 45 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="60" dependencies="31 43 44 46 53 54 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="32" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="33" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="34" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="35" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="36" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="37" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="38" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="39" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="40" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="41" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="42" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="43" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="44" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="45" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="46" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="47" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="48" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="49" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="50" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="51" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="52" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="53" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="54" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="55" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="56" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="57" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="58" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="59" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="60" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>

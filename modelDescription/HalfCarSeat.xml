<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HalfCarSeat" guid="{d4f41e2e-ec59-dc37-fa37-2ffac9f1249a}" description="Pitch-plane half car (body heave and pitch, front and rear axle on suspensions and tyres, the rear wheel seeing the front road wheelbase / speed later) with the seat at a point on the body, on a built-in road (ISO 8608 class A-H, sine, half-cosine bump or external inputs): the occupant&apos;s seat loads in, the seat motion out (seatvib seat port). Linear, exact stepping." author="seatvib developers" version="0.1.0" copyright="seatvib developers" license="MIT OR Apache-2.0" generationTool="seatvib 0.1.0" generationDateAndTime="2026-01-01T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="HalfCarSeat" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="HalfCarSeat" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <SimpleType name="RoadMode">
      <Enumeration>
        <Item name="iso8608" value="1" description="ISO 8608 random road of class road_class at speed, seed, band n_min..n_max"/>
        <Item name="sine" value="2" description="road_z = sine_amplitude sin(2 pi sine_frequency t) from t = 0"/>
        <Item name="bump" value="3" description="half-cosine bump of bump_height and bump_length at bump_position (m of road)"/>
        <Item name="external" value="4" description="road height from the input road_z"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="RoadClass">
      <Enumeration>
        <Item name="A" value="1" description="ISO 8608 class A, Gd(n0) = 16e-6 m3"/>
        <Item name="B" value="2" description="ISO 8608 class B, Gd(n0) = 64e-6 m3"/>
        <Item name="C" value="3" description="ISO 8608 class C, Gd(n0) = 256e-6 m3"/>
        <Item name="D" value="4" description="ISO 8608 class D, Gd(n0) = 1024e-6 m3"/>
        <Item name="E" value="5" description="ISO 8608 class E, Gd(n0) = 4096e-6 m3"/>
        <Item name="F" value="6" description="ISO 8608 class F, Gd(n0) = 16384e-6 m3"/>
        <Item name="G" value="7" description="ISO 8608 class G, Gd(n0) = 65536e-6 m3"/>
        <Item name="H" value="8" description="ISO 8608 class H, Gd(n0) = 262144e-6 m3"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls refused with fmi2Error or fmi2Fatal, and why"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning or fmi2Discard"/>
    <Category name="logEvents" description="State changes: initialisation, termination, reset, FMU state"/>
    <Category name="logAll" description="Everything, including every successful call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="30.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="body_mass" valueReference="0" description="Sprung body mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1200.0"/>
    </ScalarVariable>
    <ScalarVariable name="body_pitch_inertia" valueReference="1" description="Body pitch inertia about the centre of gravity G" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="2160.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_axle_to_cg" valueReference="2" description="Distance a from the front axle back to G" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="rear_axle_to_cg" valueReference="3" description="Distance b from G back to the rear axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="front_unsprung_mass" valueReference="4" description="Front axle unsprung mass (both wheels)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="80.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_unsprung_mass" valueReference="5" description="Rear axle unsprung mass (both wheels)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="80.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_suspension_stiffness" valueReference="6" description="Front suspension spring (both wheels)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="40000.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_suspension_damping" valueReference="7" description="Front suspension damper (both wheels)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="3000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_suspension_stiffness" valueReference="8" description="Rear suspension spring (both wheels)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="40000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_suspension_damping" valueReference="9" description="Rear suspension damper (both wheels)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="3000.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_tyre_stiffness" valueReference="10" description="Front tyre vertical stiffness (both wheels, no tyre damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="400000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_tyre_stiffness" valueReference="11" description="Rear tyre vertical stiffness (both wheels, no tyre damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="400000.0"/>
    </ScalarVariable>
    <ScalarVariable name="seat_ahead_of_cg" valueReference="12" description="Seat point O: distance ahead of G (negative: behind)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="seat_above_cg" valueReference="13" description="Seat point O: height above G (negative: below)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="road_mode" valueReference="14" description="Road source: iso8608, sine, bump or external (input road_z)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RoadMode" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="road_class" valueReference="15" description="ISO 8608 road class A..H: Gd(n0) = 16e-6 * 4^(class index) m3" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RoadClass" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="16" description="Vehicle speed: road distance = speed * time (&gt; 0 in iso8608 and bump modes)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="17" description="Seed of the ISO 8608 profile (SplitMix64): same seed, same road" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="n_min" valueReference="18" description="Lowest spatial frequency of the ISO 8608 profile, cycles/m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="0.011"/>
    </ScalarVariable>
    <ScalarVariable name="n_max" valueReference="19" description="Highest spatial frequency of the ISO 8608 profile, cycles/m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="2.83"/>
    </ScalarVariable>
    <ScalarVariable name="road_lines_per_octave" valueReference="20" description="Cosine lines per octave of the ISO 8608 profile (cost: one cosine per line and wheel per step)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="32"/>
    </ScalarVariable>
    <ScalarVariable name="road_fade_in_length" valueReference="21" description="The ISO 8608 profile fades in from 0 over this road length (raised cosine), so the vehicle starts in equilibrium; 0: no fade" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="sine_amplitude" valueReference="22" description="Sine mode: road height amplitude" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sine_frequency" valueReference="23" description="Sine mode: temporal frequency at the wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="bump_height" valueReference="24" description="Bump mode: height of the half-cosine bump" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="bump_length" valueReference="25" description="Bump mode: length of the bump along the road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="bump_position" valueReference="26" description="Bump mode: road distance from the front wheel&apos;s start to the bump&apos;s start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="seat_Fx" valueReference="27" description="Occupant&apos;s dynamic fore-and-aft load on the seat along +X (plant output seat_Fx); acts on the body at the seat point (through its moment: the body has no fore-and-aft freedom)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="seat_Fz" valueReference="28" description="Occupant&apos;s dynamic vertical load on the seat along +Z (plant output seat_Fz); acts on the body at the seat point" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="seat_My" valueReference="29" description="Occupant&apos;s dynamic pitch moment on the seat about +Y (plant output seat_My); acts on the body" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_z" valueReference="30" description="External mode: road height under the front wheel (held over each step)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_z_rear_input" valueReference="31" description="External mode: road height under the rear wheel (held over each step; feed it the front road delayed by wheelbase / speed for a single track)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="seat_x" valueReference="32" description="Seat fore-and-aft displacement (forward +): seat_above_cg * body_pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="seat_z" valueReference="33" description="Seat vertical displacement (up +): body_z - seat_ahead_of_cg * body_pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="seat_pitch" valueReference="34" description="Seat pitch (forward lean +): body_pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="seat_vx" valueReference="35" description="Seat fore-and-aft velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="seat_vz" valueReference="36" description="Seat vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="seat_pitch_rate" valueReference="37" description="Seat pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="seat_ax" valueReference="38" description="Absolute seat fore-and-aft acceleration (linearised)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="seat_az" valueReference="39" description="Absolute seat vertical acceleration (without g)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="seat_pitch_acc" valueReference="40" description="Seat pitch acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="road_z_front" valueReference="41" description="Road height under the front wheel (generated, or road_z in external mode)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="road_z_rear" valueReference="42" description="Road height under the rear wheel (the front road wheelbase / speed earlier, or road_z_rear_input in external mode)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="body_z" valueReference="43" description="Body heave at the centre of gravity (up +)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="body_pitch" valueReference="44" description="Body pitch (forward lean, nose down +)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="front_unsprung_z" valueReference="45" description="Front axle vertical displacement" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="rear_unsprung_z" valueReference="46" description="Rear axle vertical displacement" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="front_suspension_deflection" valueReference="47" description="Front suspension deflection body_z - a body_pitch - front_unsprung_z (extension +)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="rear_suspension_deflection" valueReference="48" description="Rear suspension deflection body_z + b body_pitch - rear_unsprung_z (extension +)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="road_Gd_n0" valueReference="49" description="ISO 8608 Gd(n0) of road_class at n0 = 0.1 cycles/m" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m3"/>
    </ScalarVariable>
    <ScalarVariable name="road_rms" valueReference="50" description="Standard deviation of the ISO 8608 road of road_class over n_min..n_max" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wheelbase" valueReference="51" description="Wheelbase front_axle_to_cg + rear_axle_to_cg" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear_wheel_delay" valueReference="52" description="Delay of the rear wheel&apos;s road behind the front wheel&apos;s: wheelbase / speed (0 in external mode with speed &lt;= 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s" displayUnit="ms"/>
    </ScalarVariable>
    <ScalarVariable name="body_vz" valueReference="53" description="Body heave velocity at the centre of gravity (a continuous state in Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real derivative="44" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body_pitch_rate" valueReference="54" description="Body pitch rate (a continuous state in Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real derivative="45" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="front_unsprung_vz" valueReference="55" description="Front axle vertical velocity (a continuous state in Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real derivative="46" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rear_unsprung_vz" valueReference="56" description="Rear axle vertical velocity (a continuous state in Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real derivative="47" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body_az" valueReference="57" description="Absolute body heave acceleration at the centre of gravity (the derivative of body_vz)" causality="local" variability="continuous" initial="calculated">
      <Real derivative="54" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body_pitch_acc" valueReference="58" description="Body pitch acceleration (the derivative of body_pitch_rate)" causality="local" variability="continuous" initial="calculated">
      <Real derivative="55" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="front_unsprung_az" valueReference="59" description="Absolute front axle vertical acceleration (the derivative of front_unsprung_vz)" causality="local" variability="continuous" initial="calculated">
      <Real derivative="56" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rear_unsprung_az" valueReference="60" description="Absolute rear axle vertical acceleration (the derivative of rear_unsprung_vz)" causality="local" variability="continuous" initial="calculated">
      <Real derivative="57" unit="m/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="33" dependencies="45" dependenciesKind="dependent"/>
      <Unknown index="34" dependencies="44 45" dependenciesKind="dependent dependent"/>
      <Unknown index="35" dependencies="45" dependenciesKind="dependent"/>
      <Unknown index="36" dependencies="55" dependenciesKind="dependent"/>
      <Unknown index="37" dependencies="54 55" dependenciesKind="dependent dependent"/>
      <Unknown index="38" dependencies="55" dependenciesKind="dependent"/>
      <Unknown index="39" dependencies="28 29 30 44 45 46 47 54 55 56 57" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="28 29 30 44 45 46 47 54 55 56 57" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="28 29 30 44 45 46 47 54 55 56 57" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="31" dependenciesKind="dependent"/>
      <Unknown index="43" dependencies="32" dependenciesKind="dependent"/>
      <Unknown index="44" dependencies="44" dependenciesKind="dependent"/>
      <Unknown index="45" dependencies="45" dependenciesKind="dependent"/>
      <Unknown index="46" dependencies="46" dependenciesKind="dependent"/>
      <Unknown index="47" dependencies="47" dependenciesKind="dependent"/>
      <Unknown index="48" dependencies="44 45 46" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="49" dependencies="44 45 47" dependenciesKind="dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="54" dependencies="54" dependenciesKind="dependent"/>
      <Unknown index="55" dependencies="55" dependenciesKind="dependent"/>
      <Unknown index="56" dependencies="56" dependenciesKind="dependent"/>
      <Unknown index="57" dependencies="57" dependenciesKind="dependent"/>
      <Unknown index="58" dependencies="29 44 45 46 47 54 55 56 57" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="28 29 30 44 45 46 47 54 55 56 57" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="31 44 45 46 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="32 44 45 47 54 55 57" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

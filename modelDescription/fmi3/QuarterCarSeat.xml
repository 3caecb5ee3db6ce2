<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="QuarterCarSeat" instantiationToken="{5df973ae-3b2a-33be-4e1b-2084c4915050}" description="Quarter car (unsprung mass on the tyre, sprung cab floor on the suspension, seat frame on a seat suspension) on a built-in road (ISO 8608 class A-H, sine, half-cosine bump or external input): the occupant&apos;s seat load in, the seat motion out (seatvib seat port). Linear, exact stepping." author="seatvib developers" version="0.1.0" copyright="seatvib developers" license="MIT OR Apache-2.0" generationTool="seatvib 0.1.0" generationDateAndTime="2026-01-01T00:00:00Z" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="QuarterCarSeat" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="QuarterCarSeat" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="1/m" unit="1/m"/>
    <Float64Type name="m [mm]" unit="m" displayUnit="mm"/>
    <Float64Type name="Hz" unit="Hz"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="rad [deg]" unit="rad" displayUnit="deg"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="m/s2 [g]" unit="m/s2" displayUnit="g"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="m3" unit="m3"/>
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
    <Float64 name="sprung_mass" valueReference="0" description="Sprung mass (cab floor, a quarter of the vehicle body)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" start="300.0"/>
    <Float64 name="unsprung_mass" valueReference="1" description="Unsprung mass (wheel, hub, brake, axle share)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" start="40.0"/>
    <Float64 name="suspension_stiffness" valueReference="2" description="Suspension spring between unsprung and sprung mass" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" start="20000.0"/>
    <Float64 name="suspension_damping" valueReference="3" description="Suspension damper between unsprung and sprung mass" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" start="1500.0"/>
    <Float64 name="tyre_stiffness" valueReference="4" description="Tyre vertical stiffness (point contact, no tyre damping)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" start="200000.0"/>
    <Float64 name="seat_mass" valueReference="5" description="Seat frame mass (cushion, pan, slide) above the seat suspension" causality="parameter" variability="fixed" initial="exact" declaredType="kg" start="10.0"/>
    <Float64 name="seat_stiffness" valueReference="6" description="Seat suspension spring between sprung mass and seat frame (default: a stiff mount, seat = sprung mass as in B6; a passive suspension seat is about 8e3)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" start="1000000.0"/>
    <Float64 name="seat_damping" valueReference="7" description="Seat suspension damper between sprung mass and seat frame (a passive suspension seat is about 400)" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" start="2000.0"/>
    <Enumeration name="road_mode" valueReference="8" description="Road source: iso8608, sine, bump or external (input road_z)" causality="parameter" variability="fixed" initial="exact" declaredType="RoadMode" start="1"/>
    <Enumeration name="road_class" valueReference="9" description="ISO 8608 road class A..H: Gd(n0) = 16e-6 * 4^(class index) m3" causality="parameter" variability="fixed" initial="exact" declaredType="RoadClass" start="3"/>
    <Float64 name="speed" valueReference="10" description="Vehicle speed: road distance = speed * time (&gt; 0 in iso8608 and bump modes)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" start="20.0"/>
    <Int32 name="seed" valueReference="11" description="Seed of the ISO 8608 profile (SplitMix64): same seed, same road" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="n_min" valueReference="12" description="Lowest spatial frequency of the ISO 8608 profile, cycles/m" causality="parameter" variability="fixed" initial="exact" declaredType="1/m" start="0.011"/>
    <Float64 name="n_max" valueReference="13" description="Highest spatial frequency of the ISO 8608 profile, cycles/m" causality="parameter" variability="fixed" initial="exact" declaredType="1/m" start="2.83"/>
    <Int32 name="road_lines_per_octave" valueReference="14" description="Cosine lines per octave of the ISO 8608 profile (cost: one cosine per line and wheel per step)" causality="parameter" variability="fixed" initial="exact" start="32"/>
    <Float64 name="road_fade_in_length" valueReference="15" description="The ISO 8608 profile fades in from 0 over this road length (raised cosine), so the vehicle starts in equilibrium; 0: no fade" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" start="10.0"/>
    <Float64 name="sine_amplitude" valueReference="16" description="Sine mode: road height amplitude" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" start="0.01"/>
    <Float64 name="sine_frequency" valueReference="17" description="Sine mode: temporal frequency at the wheel" causality="parameter" variability="fixed" initial="exact" declaredType="Hz" start="1.0"/>
    <Float64 name="bump_height" valueReference="18" description="Bump mode: height of the half-cosine bump" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" start="0.05"/>
    <Float64 name="bump_length" valueReference="19" description="Bump mode: length of the bump along the road" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" start="1.0"/>
    <Float64 name="bump_position" valueReference="20" description="Bump mode: road distance from the front wheel&apos;s start to the bump&apos;s start" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" start="10.0"/>
    <Float64 name="seat_Fx" valueReference="21" description="Occupant&apos;s fore-and-aft load on the seat (plant output seat_Fx); accepted, not used: a quarter car has no fore-and-aft freedom" causality="input" variability="continuous" declaredType="N" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Float64 name="seat_Fz" valueReference="22" description="Occupant&apos;s dynamic vertical load on the seat along +Z (plant output seat_Fz); acts on the seat frame" causality="input" variability="continuous" declaredType="N" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Float64 name="seat_My" valueReference="23" description="Occupant&apos;s pitch moment on the seat (plant output seat_My); accepted, not used: a quarter car has no pitch freedom" causality="input" variability="continuous" declaredType="N.m" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Float64 name="road_z" valueReference="24" description="External mode: road height under the tyre (held over each step)" causality="input" variability="continuous" declaredType="m [mm]" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="seat_x" valueReference="25" description="Seat fore-and-aft displacement (always 0: no fore-and-aft freedom)" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="seat_z" valueReference="26" description="Seat vertical displacement (up +): the seat frame" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="seat_pitch" valueReference="27" description="Seat pitch (always 0: no pitch freedom)" causality="output" variability="continuous" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="seat_vx" valueReference="28" description="Seat fore-and-aft velocity (always 0)" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="seat_vz" valueReference="29" description="Seat vertical velocity" causality="output" variability="continuous" initial="calculated" derivative="26" declaredType="m/s"/>
    <Float64 name="seat_pitch_rate" valueReference="30" description="Seat pitch rate (always 0)" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="seat_ax" valueReference="31" description="Absolute seat fore-and-aft acceleration (always 0)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2 [g]"/>
    <Float64 name="seat_az" valueReference="32" description="Absolute seat vertical acceleration (without g; feeds through from seat_Fz)" causality="output" variability="continuous" initial="calculated" derivative="29" declaredType="m/s2 [g]"/>
    <Float64 name="seat_pitch_acc" valueReference="33" description="Seat pitch acceleration (always 0)" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="road_z_front" valueReference="34" description="Road height under the tyre (generated, or road_z in external mode)" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="sprung_z" valueReference="35" description="Sprung mass (cab floor) vertical displacement" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="unsprung_z" valueReference="36" description="Unsprung mass vertical displacement" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="sprung_az" valueReference="37" description="Absolute sprung mass vertical acceleration" causality="output" variability="continuous" initial="calculated" derivative="43" declaredType="m/s2 [g]"/>
    <Float64 name="suspension_deflection" valueReference="38" description="Suspension deflection sprung_z - unsprung_z (extension +)" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="seat_suspension_deflection" valueReference="39" description="Seat suspension deflection seat_z - sprung_z (extension +)" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="road_Gd_n0" valueReference="40" description="ISO 8608 Gd(n0) of road_class at n0 = 0.1 cycles/m" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="m3"/>
    <Float64 name="road_rms" valueReference="41" description="Standard deviation of the ISO 8608 road of road_class over n_min..n_max" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="unsprung_vz" valueReference="42" description="Unsprung mass vertical velocity (a continuous state in Model Exchange)" causality="local" variability="continuous" initial="calculated" derivative="36" declaredType="m/s"/>
    <Float64 name="sprung_vz" valueReference="43" description="Sprung mass vertical velocity (a continuous state in Model Exchange)" causality="local" variability="continuous" initial="calculated" derivative="35" declaredType="m/s"/>
    <Float64 name="unsprung_az" valueReference="44" description="Absolute unsprung mass vertical acceleration (the derivative of unsprung_vz)" causality="local" variability="continuous" initial="calculated" derivative="42" declaredType="m/s2"/>
    <Float64 name="time" valueReference="45" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies="26" dependenciesKind="dependent"/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="29" dependencies="29" dependenciesKind="dependent"/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies="22 26 29 35 43" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies="24" dependenciesKind="dependent"/>
    <Output valueReference="35" dependencies="35" dependenciesKind="dependent"/>
    <Output valueReference="36" dependencies="36" dependenciesKind="dependent"/>
    <Output valueReference="37" dependencies="26 29 35 36 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="38" dependencies="35 36" dependenciesKind="dependent dependent"/>
    <Output valueReference="39" dependencies="26 35" dependenciesKind="dependent dependent"/>
    <ContinuousStateDerivative valueReference="42" dependencies="42" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="43" dependencies="43" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="29" dependencies="29" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="44" dependencies="24 35 36 42 43" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="37" dependencies="26 29 35 36 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="32" dependencies="22 26 29 35 43" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="25" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="26" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="27" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="28" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="29" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="30" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="31" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="32" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="33" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="34" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="35" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="36" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="37" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="38" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="39" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="40" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="41" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="42" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="43" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="44" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>

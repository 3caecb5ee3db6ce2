<?xml version="1.0" encoding="UTF-8"?>
<!-- OSP-IS variable groups of PolePlacementController (written by seatvib 0.1.0 from the FMU's variable table; place next to PolePlacementController.fmu) -->
<OspModelDescription xmlns="https://open-simulation-platform.com/OspModelDescription/1.0.1" version="1.0">
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <VariableGroups>
    <Force name="actuator_force">
      <Variable ref="Fx" unit="N" axis="x"/>
      <Variable ref="Fz" unit="N" axis="z"/>
    </Force>
    <Torque name="actuator_moment">
      <Variable ref="My" unit="N.m" axis="y"/>
    </Torque>
    <LinearVelocity name="pelvis_velocity">
      <Variable ref="x1_dot" unit="m/s" axis="x"/>
      <Variable ref="z1_dot" unit="m/s" axis="z"/>
    </LinearVelocity>
    <LinearVelocity name="viscera_velocity">
      <Variable ref="s3_dot" unit="m/s"/>
    </LinearVelocity>
    <AngularVelocity name="trunk_pitch_rate">
      <Variable ref="theta1_dot" unit="rad/s" axis="y"/>
    </AngularVelocity>
    <AngularVelocity name="head_pitch_rate">
      <Variable ref="theta2_dot" unit="rad/s" axis="y"/>
    </AngularVelocity>
    <LinearDisplacement name="pelvis_displacement">
      <Variable ref="x1" unit="m" axis="x"/>
      <Variable ref="z1" unit="m" axis="z"/>
    </LinearDisplacement>
    <LinearDisplacement name="viscera_displacement">
      <Variable ref="s3" unit="m"/>
    </LinearDisplacement>
    <LinearDisplacement name="seat_displacement_x">
      <Variable ref="seat_x" unit="m" axis="x"/>
    </LinearDisplacement>
    <LinearDisplacement name="seat_displacement_z">
      <Variable ref="seat_z" unit="m" axis="z"/>
    </LinearDisplacement>
    <AngularDisplacement name="trunk_pitch">
      <Variable ref="theta1" unit="rad" axis="y"/>
    </AngularDisplacement>
    <AngularDisplacement name="head_pitch">
      <Variable ref="theta2" unit="rad" axis="y"/>
    </AngularDisplacement>
    <AngularDisplacement name="seat_rotation">
      <Variable ref="seat_pitch" unit="rad" axis="y"/>
    </AngularDisplacement>
  </VariableGroups>
</OspModelDescription>

<?xml version="1.0" encoding="UTF-8"?>
<!-- OSP-IS variable groups of HalfCarSeat (written by seatvib 0.1.0 from the FMU's variable table; place next to HalfCarSeat.fmu) -->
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <VariableGroups>
    <LinearDisplacement name="seat_displacement_x">
      <Variable ref="seat_x" unit="m" axis="x"/>
    </LinearDisplacement>
    <LinearDisplacement name="seat_displacement_z">
      <Variable ref="seat_z" unit="m" axis="z"/>
    </LinearDisplacement>
    <LinearDisplacement name="body_heave">
      <Variable ref="body_z" unit="m" axis="z"/>
    </LinearDisplacement>
    <LinearDisplacement name="front_axle_displacement">
      <Variable ref="front_unsprung_z" unit="m" axis="z"/>
    </LinearDisplacement>
    <LinearDisplacement name="rear_axle_displacement">
      <Variable ref="rear_unsprung_z" unit="m" axis="z"/>
    </LinearDisplacement>
    <LinearDisplacement name="road_height_front">
      <Variable ref="road_z_front" unit="m" axis="z"/>
    </LinearDisplacement>
    <LinearDisplacement name="road_height_rear">
      <Variable ref="road_z_rear" unit="m" axis="z"/>
    </LinearDisplacement>
    <LinearDisplacement name="road_height_front_input">
      <Variable ref="road_z" unit="m" axis="z"/>
    </LinearDisplacement>
    <LinearDisplacement name="road_height_rear_input">
      <Variable ref="road_z_rear_input" unit="m" axis="z"/>
    </LinearDisplacement>
    <AngularDisplacement name="seat_rotation">
      <Variable ref="seat_pitch" unit="rad" axis="y"/>
    </AngularDisplacement>
    <AngularDisplacement name="body_rotation">
      <Variable ref="body_pitch" unit="rad" axis="y"/>
    </AngularDisplacement>
    <LinearAcceleration name="seat_acceleration">
      <Variable ref="seat_ax" unit="m/s2" axis="x"/>
      <Variable ref="seat_az" unit="m/s2" axis="z"/>
    </LinearAcceleration>
    <AngularAcceleration name="seat_pitch_acceleration">
      <Variable ref="seat_pitch_acc" unit="rad/s2" axis="y"/>
    </AngularAcceleration>
    <LinearMechanicalPort name="seat_port_x">
      <Force name="seat_load_x">
        <Variable ref="seat_Fx" unit="N" axis="x"/>
      </Force>
      <LinearVelocity name="seat_velocity_x">
        <Variable ref="seat_vx" unit="m/s" axis="x"/>
      </LinearVelocity>
    </LinearMechanicalPort>
    <LinearMechanicalPort name="seat_port_z">
      <Force name="seat_load_z">
        <Variable ref="seat_Fz" unit="N" axis="z"/>
      </Force>
      <LinearVelocity name="seat_velocity_z">
        <Variable ref="seat_vz" unit="m/s" axis="z"/>
      </LinearVelocity>
    </LinearMechanicalPort>
    <AngularMechanicalPort name="seat_pitch_port">
      <Torque name="seat_moment">
        <Variable ref="seat_My" unit="N.m" axis="y"/>
      </Torque>
      <AngularVelocity name="seat_pitch_velocity">
        <Variable ref="seat_pitch_rate" unit="rad/s" axis="y"/>
      </AngularVelocity>
    </AngularMechanicalPort>
  </VariableGroups>
</OspModelDescription>

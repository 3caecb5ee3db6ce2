<?xml version="1.0" encoding="UTF-8"?>
<!-- OSP-IS variable groups of SeatedBody5DOF (written by seatvib 0.1.0 from the FMU's variable table; place next to SeatedBody5DOF.fmu) -->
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
    <Force name="seat_load_on_vehicle_x">
      <Variable ref="seat_load_on_vehicle_x" unit="N" axis="x"/>
    </Force>
    <Force name="seat_load_on_vehicle_z_down">
      <Variable ref="seat_load_on_vehicle_z_down" unit="N" axis="z"/>
    </Force>
    <Force name="actuator_force">
      <Variable ref="Fx" unit="N" axis="x"/>
      <Variable ref="Fz" unit="N" axis="z"/>
    </Force>
    <Torque name="seat_moment_on_vehicle">
      <Variable ref="seat_load_on_vehicle_My_nose_up" unit="N.m" axis="y"/>
    </Torque>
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
    <LinearDisplacement name="seat_displacement_x">
      <Variable ref="seat_x" unit="m" axis="x"/>
    </LinearDisplacement>
    <LinearDisplacement name="seat_displacement_z">
      <Variable ref="seat_z" unit="m" axis="z"/>
    </LinearDisplacement>
    <LinearDisplacement name="seat_integrated_displacement_x">
      <Variable ref="seat_x_integrated" unit="m" axis="x"/>
    </LinearDisplacement>
    <LinearDisplacement name="seat_integrated_displacement_z">
      <Variable ref="seat_z_integrated" unit="m" axis="z"/>
    </LinearDisplacement>
    <LinearDisplacement name="pelvis_displacement">
      <Variable ref="x1" unit="m" axis="x"/>
      <Variable ref="z1" unit="m" axis="z"/>
    </LinearDisplacement>
    <LinearDisplacement name="viscera_displacement">
      <Variable ref="s3" unit="m"/>
    </LinearDisplacement>
    <AngularDisplacement name="seat_rotation">
      <Variable ref="seat_pitch" unit="rad" axis="y"/>
    </AngularDisplacement>
    <AngularDisplacement name="seat_integrated_rotation">
      <Variable ref="seat_pitch_integrated" unit="rad" axis="y"/>
    </AngularDisplacement>
    <AngularDisplacement name="trunk_pitch">
      <Variable ref="theta1" unit="rad" axis="y"/>
    </AngularDisplacement>
    <AngularDisplacement name="head_pitch">
      <Variable ref="theta2" unit="rad" axis="y"/>
    </AngularDisplacement>
    <LinearAcceleration name="pelvis_acceleration">
      <Variable ref="x1_ddot" unit="m/s2" axis="x"/>
      <Variable ref="z1_ddot" unit="m/s2" axis="z"/>
    </LinearAcceleration>
    <LinearAcceleration name="viscera_acceleration">
      <Variable ref="s3_ddot" unit="m/s2"/>
    </LinearAcceleration>
    <LinearAcceleration name="head_acceleration">
      <Variable ref="head_ax" unit="m/s2" axis="x"/>
      <Variable ref="head_az" unit="m/s2" axis="z"/>
    </LinearAcceleration>
    <AngularAcceleration name="trunk_pitch_acceleration">
      <Variable ref="theta1_ddot" unit="rad/s2" axis="y"/>
    </AngularAcceleration>
    <AngularAcceleration name="head_pitch_acceleration">
      <Variable ref="theta2_ddot" unit="rad/s2" axis="y"/>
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

<?xml version="1.0"?>
<!-- mobile_base: a differential-drive base of real shape (0.5 m long) with two driven
     wheels on continuous joints, a swivelling caster, a lidar and an IMU frame. Written
     for kr's URDF import (kr import examples/urdf/mobile_base.urdf). The root is the
     footprint frame on the floor, as ROS bases have it. Metres and radians. -->
<robot name="mobile_base">
  <link name="base_footprint"/>

  <link name="chassis">
    <visual>
      <geometry><box size="0.5 0.36 0.12"/></geometry>
    </visual>
    <collision>
      <geometry><box size="0.5 0.36 0.12"/></geometry>
    </collision>
  </link>

  <link name="left_wheel">
    <visual>
      <origin rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.08" length="0.04"/></geometry>
    </visual>
  </link>

  <link name="right_wheel">
    <visual>
      <origin rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.08" length="0.04"/></geometry>
    </visual>
  </link>

  <link name="caster_fork">
    <visual>
      <origin xyz="0 0 -0.02"/>
      <geometry><box size="0.04 0.04 0.04"/></geometry>
    </visual>
  </link>

  <link name="caster_wheel">
    <collision>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>

  <link name="lidar">
    <visual>
      <geometry><cylinder radius="0.035" length="0.05"/></geometry>
    </visual>
  </link>

  <link name="imu_link"/>

  <joint name="footprint_to_chassis" type="fixed">
    <origin xyz="0 0 0.14"/>
    <parent link="base_footprint"/>
    <child link="chassis"/>
  </joint>

  <joint name="left_wheel_joint" type="continuous">
    <origin xyz="0.1 0.2 -0.06"/>
    <parent link="chassis"/>
    <child link="left_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>

  <joint name="right_wheel_joint" type="continuous">
    <origin xyz="0.1 -0.2 -0.06"/>
    <parent link="chassis"/>
    <child link="right_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>

  <joint name="caster_swivel" type="continuous">
    <origin xyz="-0.2 0 -0.06"/>
    <parent link="chassis"/>
    <child link="caster_fork"/>
    <axis xyz="0 0 1"/>
  </joint>

  <joint name="caster_wheel_joint" type="continuous">
    <origin xyz="-0.015 0 -0.05"/>
    <parent link="caster_fork"/>
    <child link="caster_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>

  <joint name="lidar_mount" type="fixed">
    <origin xyz="0.15 0 0.085"/>
    <parent link="chassis"/>
    <child link="lidar"/>
  </joint>

  <joint name="imu_mount" type="fixed">
    <origin xyz="0 0 0.02" rpy="0 0 3.141592653589793"/>
    <parent link="chassis"/>
    <child link="imu_link"/>
  </joint>

  <gazebo reference="left_wheel"><mu1>1.0</mu1></gazebo>
</robot>

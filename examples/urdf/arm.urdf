<?xml version="1.0"?>
<!-- arm: a six-axis arm of real shape (about 1 m reach) with a two-finger parallel gripper.
     Written for kr's URDF import (kr import examples/urdf/arm.urdf): six revolute joints,
     two prismatic fingers, fixed links (a tool plate, a camera given as a mesh, a tool
     frame with no geometry). Metres and radians, as URDF is. -->
<robot name="arm">
  <material name="grey"><color rgba="0.6 0.6 0.6 1"/></material>

  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.09" length="0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.09" length="0.1"/></geometry>
    </collision>
    <inertial><mass value="4"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.016"/></inertial>
  </link>

  <link name="shoulder_link">
    <visual>
      <origin xyz="0 0 0.07"/>
      <geometry><cylinder radius="0.07" length="0.14"/></geometry>
    </visual>
  </link>

  <link name="upper_arm_link">
    <visual>
      <origin xyz="0 0 0.21"/>
      <geometry><box size="0.08 0.08 0.42"/></geometry>
    </visual>
  </link>

  <link name="forearm_link">
    <visual>
      <origin xyz="0 0 0.19"/>
      <geometry><box size="0.06 0.06 0.38"/></geometry>
    </visual>
  </link>

  <link name="wrist_1_link">
    <visual>
      <origin xyz="0 0 0.045"/>
      <geometry><cylinder radius="0.04" length="0.09"/></geometry>
    </visual>
  </link>

  <link name="wrist_2_link">
    <visual>
      <geometry><sphere radius="0.04"/></geometry>
    </visual>
  </link>

  <link name="wrist_3_link">
    <visual>
      <origin xyz="0 0 0.02"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
    </visual>
  </link>

  <link name="tool_plate">
    <visual>
      <origin xyz="0 0 0.005"/>
      <geometry><box size="0.1 0.06 0.01"/></geometry>
    </visual>
  </link>

  <link name="camera_link">
    <visual>
      <geometry><mesh filename="package://arm_description/meshes/camera.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>

  <link name="tool0"/>

  <link name="finger_left">
    <visual>
      <origin xyz="0 0 0.025"/>
      <geometry><box size="0.02 0.01 0.05"/></geometry>
    </visual>
  </link>

  <link name="finger_right">
    <visual>
      <origin xyz="0 0 0.025"/>
      <geometry><box size="0.02 0.01 0.05"/></geometry>
    </visual>
  </link>

  <joint name="shoulder_pan" type="revolute">
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="150" velocity="2.1"/>
  </joint>

  <joint name="shoulder_lift" type="revolute">
    <origin xyz="0 0 0.14"/>
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="150" velocity="2.1"/>
  </joint>

  <joint name="elbow" type="revolute">
    <origin xyz="0 0 0.42"/>
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.61799" upper="2.61799" effort="100" velocity="3.1"/>
  </joint>

  <joint name="wrist_1" type="revolute">
    <origin xyz="0 0 0.38"/>
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="28" velocity="3.2"/>
  </joint>

  <!-- the wrist's second axis is turned a quarter about x: its frame's z is the world's -y -->
  <joint name="wrist_2" type="revolute">
    <origin xyz="0 0 0.13" rpy="1.5707963267948966 0 0"/>
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0944" upper="2.0944" effort="28" velocity="3.2"/>
    <dynamics damping="0.1"/>
  </joint>

  <joint name="wrist_3" type="revolute">
    <origin xyz="0 0.04 0" rpy="-1.5707963267948966 0 0"/>
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318" upper="6.28318" effort="28" velocity="3.2"/>
  </joint>

  <joint name="wrist_3_to_tool_plate" type="fixed">
    <origin xyz="0 0 0.04"/>
    <parent link="wrist_3_link"/>
    <child link="tool_plate"/>
  </joint>

  <joint name="tool_plate_to_camera" type="fixed">
    <origin xyz="0.04 0 0.02" rpy="0 -1.5707963267948966 0"/>
    <parent link="tool_plate"/>
    <child link="camera_link"/>
  </joint>

  <joint name="tool_plate_to_tool0" type="fixed">
    <origin xyz="0 0 0.06"/>
    <parent link="tool_plate"/>
    <child link="tool0"/>
  </joint>

  <joint name="finger_left_joint" type="prismatic">
    <origin xyz="0 0.005 0.01"/>
    <parent link="tool_plate"/>
    <child link="finger_left"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.025" effort="20" velocity="0.05"/>
  </joint>

  <joint name="finger_right_joint" type="prismatic">
    <origin xyz="0 -0.005 0.01"/>
    <parent link="tool_plate"/>
    <child link="finger_right"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.025" effort="20" velocity="0.05"/>
    <mimic joint="finger_left_joint" multiplier="1" offset="0"/>
  </joint>

  <transmission name="shoulder_pan_transmission">
    <type>transmission_interface/SimpleTransmission</type>
  </transmission>
</robot>

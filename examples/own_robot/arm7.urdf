<?xml version="1.0"?>
<!-- A seven-joint arm written in the style of a vendor's published URDF: meshes under package://,
     Gazebo and transmission tags, no <mujoco> extension, the tool frame behind fixed joints. -->
<robot name="arm7" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base_link">
    <inertial><origin xyz="0 0 0.1"/><mass value="2.0"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><mesh filename="package://fake_arm_description/meshes/visual/base_link.dae"/></geometry><material name="grey"><color rgba="0.7 0.7 0.7 1"/></material></visual>
    <collision><geometry><mesh filename="package://fake_arm_description/meshes/collision/base_link.stl"/></geometry></collision>
  </link>
  <link name="link1">
    <inertial><origin xyz="0 0 0.1"/><mass value="3.0"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><mesh filename="package://fake_arm_description/meshes/visual/link1.dae"/></geometry><material name="grey"><color rgba="0.7 0.7 0.7 1"/></material></visual>
    <collision><geometry><mesh filename="package://fake_arm_description/meshes/collision/link1.stl"/></geometry></collision>
  </link>
  <link name="link2">
    <inertial><origin xyz="0 0 0.1"/><mass value="2.7"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><mesh filename="package://fake_arm_description/meshes/visual/link2.dae"/></geometry><material name="grey"><color rgba="0.7 0.7 0.7 1"/></material></visual>
    <collision><geometry><mesh filename="package://fake_arm_description/meshes/collision/link2.stl"/></geometry></collision>
  </link>
  <link name="link3">
    <inertial><origin xyz="0 0 0.1"/><mass value="2.4"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><mesh filename="package://fake_arm_description/meshes/visual/link3.dae"/></geometry><material name="grey"><color rgba="0.7 0.7 0.7 1"/></material></visual>
    <collision><geometry><mesh filename="package://fake_arm_description/meshes/collision/link3.stl"/></geometry></collision>
  </link>
  <link name="link4">
    <inertial><origin xyz="0 0 0.1"/><mass value="2.1"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><mesh filename="package://fake_arm_description/meshes/visual/link4.dae"/></geometry><material name="grey"><color rgba="0.7 0.7 0.7 1"/></material></visual>
    <collision><geometry><mesh filename="package://fake_arm_description/meshes/collision/link4.stl"/></geometry></collision>
  </link>
  <link name="link5">
    <inertial><origin xyz="0 0 0.1"/><mass value="1.8"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><mesh filename="package://fake_arm_description/meshes/visual/link5.dae"/></geometry><material name="grey"><color rgba="0.7 0.7 0.7 1"/></material></visual>
    <collision><geometry><mesh filename="package://fake_arm_description/meshes/collision/link5.stl"/></geometry></collision>
  </link>
  <link name="link6">
    <inertial><origin xyz="0 0 0.1"/><mass value="1.5"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><mesh filename="package://fake_arm_description/meshes/visual/link6.dae"/></geometry><material name="grey"><color rgba="0.7 0.7 0.7 1"/></material></visual>
    <collision><geometry><mesh filename="package://fake_arm_description/meshes/collision/link6.stl"/></geometry></collision>
  </link>
  <link name="link7">
    <inertial><origin xyz="0 0 0.1"/><mass value="1.2000000000000002"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><mesh filename="package://fake_arm_description/meshes/visual/link7.dae"/></geometry><material name="grey"><color rgba="0.7 0.7 0.7 1"/></material></visual>
    <collision><geometry><mesh filename="package://fake_arm_description/meshes/collision/link7.stl"/></geometry></collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/><child link="link1"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="80" velocity="2.0"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <transmission name="trans1"><type>transmission_interface/SimpleTransmission</type>
    <joint name="joint1"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="motor1"><mechanicalReduction>100</mechanicalReduction></actuator></transmission>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="72" velocity="2.0"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <transmission name="trans2"><type>transmission_interface/SimpleTransmission</type>
    <joint name="joint2"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="motor2"><mechanicalReduction>100</mechanicalReduction></actuator></transmission>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="64" velocity="2.0"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <transmission name="trans3"><type>transmission_interface/SimpleTransmission</type>
    <joint name="joint3"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="motor3"><mechanicalReduction>100</mechanicalReduction></actuator></transmission>
  <joint name="joint4" type="revolute">
    <parent link="link3"/><child link="link4"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.9" upper="2.9" effort="56" velocity="2.0"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <transmission name="trans4"><type>transmission_interface/SimpleTransmission</type>
    <joint name="joint4"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="motor4"><mechanicalReduction>100</mechanicalReduction></actuator></transmission>
  <joint name="joint5" type="revolute">
    <parent link="link4"/><child link="link5"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="48" velocity="2.0"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <transmission name="trans5"><type>transmission_interface/SimpleTransmission</type>
    <joint name="joint5"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="motor5"><mechanicalReduction>100</mechanicalReduction></actuator></transmission>
  <joint name="joint6" type="revolute">
    <parent link="link5"/><child link="link6"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="40" velocity="2.0"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <transmission name="trans6"><type>transmission_interface/SimpleTransmission</type>
    <joint name="joint6"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="motor6"><mechanicalReduction>100</mechanicalReduction></actuator></transmission>
  <joint name="joint7" type="revolute">
    <parent link="link6"/><child link="link7"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="32" velocity="2.0"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <transmission name="trans7"><type>transmission_interface/SimpleTransmission</type>
    <joint name="joint7"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="motor7"><mechanicalReduction>100</mechanicalReduction></actuator></transmission>
  <link name="flange"/>
  <joint name="link7_flange" type="fixed"><parent link="link7"/><child link="flange"/><origin xyz="0 0 0.05"/></joint>
  <link name="tool0"/>
  <joint name="flange_tool0" type="fixed"><parent link="flange"/><child link="tool0"/><origin xyz="0 0 0.1" rpy="0 0 1.5707963"/></joint>
  <gazebo reference="link1"><material>Gazebo/Grey</material></gazebo>
  <gazebo><plugin name="gazebo_ros_control" filename="libgazebo_ros_control.so"/></gazebo>
</robot>

<?xml version="1.0"?>
<!-- Two-joint planar arm of the paper's §4.1 (Fig. 1): two revolute joints about z, unit links
     along x, moving in the x-y plane of the base (world) frame. Gravity (-z) is normal to the
     plane of motion, so it loads no joint. The end-effector frame ee_link sits at the tip of
     link 2; MuJoCo keeps it because of the <mujoco><compiler fusestatic="false"/> extension.
     Velocity limits (30 rad/s) are a kinematic study's: entering the singular region at 0.2 m/s
     with epsilon = 0.01 turns joint 2 at up to ~19 rad/s, and the plant clamps to these limits. -->
<robot name="planar2">
  <mujoco>
    <compiler fusestatic="false" discardvisual="false" angle="radian"/>
  </mujoco>

  <material name="base_grey"><color rgba="0.35 0.35 0.38 1"/></material>
  <material name="link_orange"><color rgba="0.95 0.55 0.15 1"/></material>
  <material name="link_blue"><color rgba="0.20 0.45 0.85 1"/></material>
  <material name="joint_dark"><color rgba="0.15 0.15 0.15 1"/></material>
  <material name="ee_red"><color rgba="0.85 0.10 0.10 1"/></material>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 -0.05"/>
      <mass value="5.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.06"/>
      <geometry><cylinder radius="0.12" length="0.08"/></geometry>
      <material name="base_grey"/>
    </visual>
  </link>

  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="100" velocity="30.0"/>
  </joint>

  <!-- Link 1: 1 m along x, 1 kg rod (radius 0.04 m) with its centre of mass at 0.5 m. -->
  <link name="link1">
    <inertial>
      <origin xyz="0.5 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0837" iyz="0" izz="0.0837"/>
    </inertial>
    <visual>
      <origin xyz="0.5 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="1.0"/></geometry>
      <material name="link_orange"/>
    </visual>
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.1"/></geometry>
      <material name="joint_dark"/>
    </visual>
  </link>

  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="100" velocity="30.0"/>
  </joint>

  <link name="link2">
    <inertial>
      <origin xyz="0.5 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0837" iyz="0" izz="0.0837"/>
    </inertial>
    <visual>
      <origin xyz="0.5 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.035" length="1.0"/></geometry>
      <material name="link_blue"/>
    </visual>
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
      <material name="joint_dark"/>
    </visual>
  </link>

  <joint name="ee_joint" type="fixed">
    <parent link="link2"/>
    <child link="ee_link"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>

  <link name="ee_link">
    <inertial>
      <mass value="0.01"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="ee_red"/>
    </visual>
  </link>
</robot>

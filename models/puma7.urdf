<?xml version="1.0"?>
<!-- Seven-joint PUMA-derived arm of the paper's §4.2 (Fig. 4), built from its Denavit-Hartenberg
     table (standard DH, all a_i = 0, theta offsets 0):
       joint  1    2    3    4    5    6    7
       alpha  90  -90   90  -90   90  -90    0   deg
       d      0    0   1.0   0   1.0   0   0.3   m
     Mapping to URDF: link_i is frame i-1 rotated by Rz(q_i) (joint i turns about its z axis, so
     every joint axis is "0 0 1" with an identity origin relative to the previous joint's offset),
     and joint i+1's origin is the rest of the DH step, Tz(d_i) Rx(alpha_i): xyz="0 0 d_i",
     rpy="alpha_i 0 0". The fixed joint ee_joint carries Tz(d_7) to the end-effector frame ee_link.
     At q = 0 the arm points straight up (+z of the base). tests/controller/models_test.cc checks
     the URDF chain against the DH product to 1e-12.
     Links: cylinders along each link's z axis (the d offsets) and joint housings about each
     joint axis; masses and rod inertias are plausible values for a 2.3 m arm, not a real robot's.
     Velocity limits (100 rad/s) are those of a kinematic study, not of a real arm: the paper's
     scheme with epsilon = 0.03 flips the wrist (q5, q7) through +-pi/2 in about 35 ms, peaking
     at about 84 rad/s in puma7_artificial; the plant clamps commands to these limits, so they
     must not cut into the reproduction.
     The <mujoco> extension keeps the fixed end-effector frame when MuJoCo imports this file. -->
<robot name="puma7">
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
      <origin xyz="0 0 -0.4"/>
      <mass value="20.0"/>
      <inertia ixx="1.0" ixy="0" ixz="0" iyy="1.0" iyz="0" izz="0.2"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.45"/>
      <geometry><cylinder radius="0.12" length="0.7"/></geometry>
      <material name="base_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.8"/>
      <geometry><cylinder radius="0.3" length="0.06"/></geometry>
      <material name="base_grey"/>
    </visual>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="300" velocity="100.0"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.0"/>
      <mass value="4.0"/>
      <inertia ixx="0.0149333" ixy="0" ixz="0" iyy="0.0149333" iyz="0" izz="0.0128"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.18"/></geometry>
      <material name="joint_dark"/>
    </visual>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="300" velocity="100.0"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0.0"/>
      <mass value="4.0"/>
      <inertia ixx="0.0149333" ixy="0" ixz="0" iyy="0.0149333" iyz="0" izz="0.0128"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.18"/></geometry>
      <material name="joint_dark"/>
    </visual>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="300" velocity="100.0"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 0 0.5"/>
      <mass value="10.0"/>
      <inertia ixx="0.842333" ixy="0" ixz="0" iyy="0.842333" iyz="0" izz="0.018"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.18"/></geometry>
      <material name="joint_dark"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.5"/>
      <geometry><cylinder radius="0.06" length="1.0"/></geometry>
      <material name="link_orange"/>
    </visual>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 1.0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="300" velocity="100.0"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.0"/>
      <mass value="3.0"/>
      <inertia ixx="0.0112" ixy="0" ixz="0" iyy="0.0112" iyz="0" izz="0.0096"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.18"/></geometry>
      <material name="joint_dark"/>
    </visual>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="300" velocity="100.0"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0.5"/>
      <mass value="8.0"/>
      <inertia ixx="0.673867" ixy="0" ixz="0" iyy="0.673867" iyz="0" izz="0.0144"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.18"/></geometry>
      <material name="joint_dark"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.5"/>
      <geometry><cylinder radius="0.06" length="1.0"/></geometry>
      <material name="link_orange"/>
    </visual>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 1.0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="300" velocity="100.0"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.0"/>
      <mass value="2.0"/>
      <inertia ixx="0.00746667" ixy="0" ixz="0" iyy="0.00746667" iyz="0" izz="0.0064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.18"/></geometry>
      <material name="joint_dark"/>
    </visual>
  </link>
  <joint name="joint7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="300" velocity="100.0"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="0 0 0.15"/>
      <mass value="1.0"/>
      <inertia ixx="0.0079" ixy="0" ixz="0" iyy="0.0079" iyz="0" izz="0.0008"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.18"/></geometry>
      <material name="joint_dark"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.15"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
      <material name="link_orange"/>
    </visual>
  </link>
  <joint name="ee_joint" type="fixed">
    <parent link="link7"/>
    <child link="ee_link"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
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

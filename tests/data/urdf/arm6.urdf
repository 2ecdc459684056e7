<?xml version="1.0"?>
<!-- Six revolute joints with the UR5's published kinematic parameters (DH: d1 0.089159, a2 -0.425, a3 -0.39225, d4 0.10915, d5 0.09465, d6 0.0823), written for the tests: a 6-DOF arm whose augmented task is five end-effector rows and one constraint row. -->
<robot name="arm6">
  <link name="base_link"><inertial><origin xyz="0 0 0.05"/><mass value="4.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="link1"><inertial><origin xyz="0 0 0.05"/><mass value="3.6"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="link2"><inertial><origin xyz="0 0 0.05"/><mass value="3.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="link3"><inertial><origin xyz="0 0 0.05"/><mass value="2.8"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="link4"><inertial><origin xyz="0 0 0.05"/><mass value="2.4"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="link5"><inertial><origin xyz="0 0 0.05"/><mass value="2.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="link6"><inertial><origin xyz="0 0 0.05"/><mass value="1.6"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="tool0"/>
  <joint name="joint1" type="revolute"><parent link="base_link"/><child link="link1"/><origin xyz="0 0 0.089159" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" velocity="3.15" effort="150"/></joint>
  <joint name="joint2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0 0 0" rpy="1.570796327 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" velocity="3.15" effort="150"/></joint>
  <joint name="joint3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="-0.425 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3.14" upper="3.14" velocity="3.15" effort="150"/></joint>
  <joint name="joint4" type="revolute"><parent link="link3"/><child link="link4"/><origin xyz="-0.39225 0 0.10915" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" velocity="3.2" effort="28"/></joint>
  <joint name="joint5" type="revolute"><parent link="link4"/><child link="link5"/><origin xyz="0 -0.09465 0" rpy="1.570796327 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" velocity="3.2" effort="28"/></joint>
  <joint name="joint6" type="revolute"><parent link="link5"/><child link="link6"/><origin xyz="0 0.0823 0" rpy="-1.570796327 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" velocity="3.2" effort="28"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="link6"/><child link="tool0"/><origin xyz="0 0 0" rpy="0 0 0"/></joint>
</robot>

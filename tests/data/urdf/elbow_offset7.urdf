<?xml version="1.0"?>
<!-- Seven revolute joints with the Franka Panda's published kinematic parameters (modified DH; flange d = 0.107), written for the tests: the elbow is offset from the shoulder-wrist line (a = 0.0825), so the elbow joint q4 can be the constraint task beside the full tool pose (on a shoulder-roll-elbow-spherical-wrist arm such as examples/own_robot/arm7.urdf it cannot: the augmented Jacobian is singular everywhere). -->
<robot name="elbow_offset7">
  <link name="base_link"><inertial><origin xyz="0 0 0.05"/><mass value="4.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="link1"><inertial><origin xyz="0 0 0.05"/><mass value="3.6"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="link2"><inertial><origin xyz="0 0 0.05"/><mass value="3.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="link3"><inertial><origin xyz="0 0 0.05"/><mass value="2.8"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="link4"><inertial><origin xyz="0 0 0.05"/><mass value="2.4"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="link5"><inertial><origin xyz="0 0 0.05"/><mass value="2.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="link6"><inertial><origin xyz="0 0 0.05"/><mass value="1.6"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="link7"><inertial><origin xyz="0 0 0.05"/><mass value="1.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="tool0"/>
  <joint name="joint1" type="revolute"><parent link="base_link"/><child link="link1"/><origin xyz="0 0 0.333" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/></joint>
  <joint name="joint2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0 0 0" rpy="-1.570796327 0 0"/><axis xyz="0 0 1"/><limit lower="-1.7628" upper="1.7628" velocity="2.175" effort="87"/></joint>
  <joint name="joint3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0 -0.316 0" rpy="1.570796327 0 0"/><axis xyz="0 0 1"/><limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/></joint>
  <joint name="joint4" type="revolute"><parent link="link3"/><child link="link4"/><origin xyz="0.0825 0 0" rpy="1.570796327 0 0"/><axis xyz="0 0 1"/><limit lower="-3.0718" upper="-0.0698" velocity="2.175" effort="87"/></joint>
  <joint name="joint5" type="revolute"><parent link="link4"/><child link="link5"/><origin xyz="-0.0825 0.384 0" rpy="-1.570796327 0 0"/><axis xyz="0 0 1"/><limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/></joint>
  <joint name="joint6" type="revolute"><parent link="link5"/><child link="link6"/><origin xyz="0 0 0" rpy="1.570796327 0 0"/><axis xyz="0 0 1"/><limit lower="-0.0175" upper="3.7525" velocity="2.61" effort="12"/></joint>
  <joint name="joint7" type="revolute"><parent link="link6"/><child link="link7"/><origin xyz="0.088 0 0" rpy="1.570796327 0 0"/><axis xyz="0 0 1"/><limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="link7"/><child link="tool0"/><origin xyz="0 0 0.107" rpy="0 0 0"/></joint>
</robot>

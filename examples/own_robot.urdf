<?xml version="1.0"?>
<!-- A user's own robot for the examples: a three-joint planar arm (links 0.5, 0.4, 0.3 m, joints
     about z), as published: no <mujoco> block, a fixed joint to the tool frame. The examples track
     the tool's x and y and use the tool's orientation about z as the constraint task. -->
<robot name="own_planar3">
  <link name="base"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="50" velocity="3.0"/>
  </joint>
  <link name="upper"/>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="fore"/>
    <origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="30" velocity="3.0"/>
  </joint>
  <link name="fore"/>
  <joint name="wrist" type="revolute">
    <parent link="fore"/><child link="hand"/>
    <origin xyz="0.4 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="10" velocity="3.0"/>
  </joint>
  <link name="hand"/>
  <joint name="tool_mount" type="fixed">
    <parent link="hand"/><child link="tool"/>
    <origin xyz="0.3 0 0"/>
  </joint>
  <link name="tool"/>
</robot>

<?xml version="1.0"?>
<!-- Written for the tests: a prismatic joint, a continuous joint without <limit>, a revolute joint,
     a branch off the chain (a gripper finger, frozen), and the tip behind two fixed joints. No
     <mujoco> block, no meshes, one link without an inertial. -->
<robot name="features_mimic">
  <link name="world_base"><inertial><mass value="5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <visual><geometry><box size="0.2 0.2 0.1"/></geometry></visual></link>
  <joint name="slide" type="prismatic"><parent link="world_base"/><child link="carriage"/>
    <axis xyz="1 0 0"/><limit lower="-0.5" upper="0.5" effort="100" velocity="1.0"/></joint>
  <link name="carriage"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="spin" type="continuous"><parent link="carriage"/><child link="arm"/>
    <origin xyz="0 0 0.2"/><axis xyz="0 0 1"/></joint>
  <link name="arm"><inertial><origin xyz="0.2 0 0"/><mass value="1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><origin xyz="0.2 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.03" length="0.4"/></geometry></visual></link>
  <joint name="elbow" type="revolute"><parent link="arm"/><child link="forearm"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="20" velocity="3.0"/></joint>
  <link name="forearm"><inertial><origin xyz="0.15 0 0"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/></inertial></link>
  <joint name="finger_joint" type="prismatic"><parent link="forearm"/><child link="finger"/>
    <origin xyz="0.3 0.05 0"/><axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="5" velocity="0.1"/><mimic joint="elbow" multiplier="0.01"/></joint>
  <link name="finger"><inertial><mass value="0.05"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial></link>
  <joint name="forearm_flange" type="fixed"><parent link="forearm"/><child link="flange"/><origin xyz="0.3 0 0"/></joint>
  <link name="flange"/>
  <joint name="flange_tip" type="fixed"><parent link="flange"/><child link="tip"/><origin xyz="0.05 0 0"/></joint>
  <link name="tip"/>
</robot>

<?xml version="1.0"?>
<!-- Test fixture (tests/data/share/augtask_fixture): a two-joint arm written as vendors publish
     theirs, installed in the ROS share/NAME layout. link1's visual is a COLLADA mesh of this
     package (converted at load); link2's visual is missing from the package and the hand's names
     a package that is nowhere (both drawn as capsules, one warning); the two fingers are
     prismatic, the second a mimic joint, off the base-to-tip chain (held fixed). -->
<robot name="augtask_fixture">
  <link name="base_link"/>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/><child link="link1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="2" effort="10"/>
  </joint>
  <link name="link1">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="package://augtask_fixture/meshes/tetra.dae"/></geometry></visual>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="2" effort="10"/>
  </joint>
  <link name="link2">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="package://augtask_fixture/meshes/not_shipped.stl"/></geometry></visual>
  </link>
  <joint name="flange" type="fixed">
    <parent link="link2"/><child link="hand"/><origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <link name="hand">
    <inertial><mass value="0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="package://no_such_package/meshes/hand.stl"/></geometry></visual>
  </link>
  <joint name="finger_joint1" type="prismatic">
    <parent link="hand"/><child link="finger1"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="10"/>
  </joint>
  <link name="finger1"><inertial><mass value="0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="finger_joint2" type="prismatic">
    <parent link="hand"/><child link="finger2"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="10"/>
    <mimic joint="finger_joint1"/>
  </joint>
  <link name="finger2"><inertial><mass value="0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
</robot>

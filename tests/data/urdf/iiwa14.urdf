<?xml version="1.0"?>
<!-- Drake's KUKA LBR iiwa14 (iiwa14_no_collision.urdf), for the controller's chain and Drake's
     simulated iiwa in tests/drivers/. From github.com/RobotLocomotion/models (drake_models),
     iiwa_description/urdf/iiwa14_no_collision.urdf at commit 4723170e1c8ee8bc59c342bb5c491ab8f263f1fb
     (Drake's changes under Drake's BSD-3-Clause; the model derives from SalvoVirga/iiwa_stack, BSD-3-Clause:
     see that folder's LICENSE.TXT and iiwa_stack.LICENSE.txt). Kinematics, limits, inertias,
     damping and the <transmission> tags (Drake builds its actuators from them: gear ratios,
     rotor inertias) are Drake's, unchanged. Changed here: every visual mesh (package://
     drake_models/..., downloaded on first use) is replaced by one cylinder per link; the Gazebo
     tags, Drake's <self_collision_checking> and <frame> extensions and the colours are removed
     (licences: tests/data/urdf/iiwa14.LICENSE.txt). -->
<!-- ===================================================================== -->
<!-- Collision models: All collision models are omitted in this version of
     the iiwa arm.-->
<!-- ===================================================================== -->
<robot xmlns:drake="http://drake.mit.edu" xmlns:xacro="http://www.ros.org/wiki/xacro" name="iiwa14">
  <!-- Defines a base link that will serve as the model's root. -->
  <link name="base"/>
  <!--joint between {parent} and link_0-->
  <joint name="iiwa_base_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <parent link="base"/>
    <child link="iiwa_link_0"/>
  </joint>
  <link name="iiwa_link_0">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.1 0 0.07"/>
      <mass value="5"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.03"/>
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.06"/>
      <geometry>
        <cylinder length="0.12" radius="0.1"/>
      </geometry>
    </visual>
  </link>
  <!-- joint between link_0 and link_1 -->
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="iiwa_link_1"/>
    <origin rpy="0 0 0" xyz="0 0 0.1575"/>
    <axis xyz="0 0 1"/>
    <limit drake:acceleration="8.57" effort="320" lower="-2.96705972839" upper="2.96705972839" velocity="1.4835298641951802"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_1">
    <inertial>
      <origin rpy="0 0 0" xyz="0 -0.03 0.12"/>
      <mass value="5.76"/>
      <inertia ixx="0.033" ixy="0" ixz="0" iyy="0.0333" iyz="0" izz="0.0123"/>
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.1"/>
      <geometry>
        <cylinder length="0.2" radius="0.07"/>
      </geometry>
    </visual>
  </link>
  <!-- joint between link_1 and link_2 -->
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="iiwa_link_1"/>
    <child link="iiwa_link_2"/>
    <origin rpy="1.570796326794897   0 3.141592653589793" xyz="0 0 0.2025"/>
    <axis xyz="0 0 1"/>
    <limit drake:acceleration="8.57" effort="320" lower="-2.09439510239" upper="2.09439510239" velocity="1.4835298641951802"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_2">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0003 0.059 0.042"/>
      <mass value="6.35"/>
      <!-- 3.95 kuka CAD value-->
      <!--4 Original Drake URDF value-->
      <inertia ixx="0.0305" ixy="0" ixz="0" iyy="0.011" iyz="0" izz="0.0304"/>
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.0"/>
      <geometry>
        <cylinder length="0.1" radius="0.07"/>
      </geometry>
    </visual>
  </link>
  <!-- joint between link_2 and link_3 -->
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="iiwa_link_2"/>
    <child link="iiwa_link_3"/>
    <origin rpy="1.570796326794897 0 3.141592653589793" xyz="0 0.2045 0"/>
    <axis xyz="0 0 1"/>
    <limit drake:acceleration="8.74" effort="176" lower="-2.96705972839" upper="2.96705972839" velocity="1.7453292519943295"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_3">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0.03 0.13"/>
      <mass value="3.5"/>
      <!--3.18 kuka CAD value-->
      <!--3 Original Drake URDF value-->
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.0238" iyz="0" izz="0.0076"/>
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.1"/>
      <geometry>
        <cylinder length="0.2" radius="0.07"/>
      </geometry>
    </visual>
  </link>
  <!-- joint between link_3 and link_4 -->
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="iiwa_link_3"/>
    <child link="iiwa_link_4"/>
    <origin rpy="1.570796326794897 0 0" xyz="0 0 0.2155"/>
    <axis xyz="0 0 1"/>
    <limit drake:acceleration="11.36" effort="176" lower="-2.09439510239" upper="2.09439510239" velocity="1.3089969389957472"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_4">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0.067 0.034"/>
      <mass value="3.5"/>
      <!--2.74 kuka CAD value-->
      <!--2.7 Original Drake URDF value-->
      <inertia ixx="0.017" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.0164"/>
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.0"/>
      <geometry>
        <cylinder length="0.1" radius="0.07"/>
      </geometry>
    </visual>
  </link>
  <!-- joint between link_4 and link_5 -->
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="iiwa_link_4"/>
    <child link="iiwa_link_5"/>
    <origin rpy="-1.570796326794897 3.141592653589793 0" xyz="0 0.1845 0"/>
    <axis xyz="0 0 1"/>
    <limit drake:acceleration="12.23" effort="110" lower="-2.96705972839" upper="2.96705972839" velocity="2.2689280275926285"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_5">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0001 0.021 0.076"/>
      <mass value="3.5"/>
      <!--1.69 kuka CAD value-->
      <!--1.7 Original Drake URDF value-->
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.0087" iyz="0" izz="0.00449"/>
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.1"/>
      <geometry>
        <cylinder length="0.2" radius="0.06"/>
      </geometry>
    </visual>
  </link>
  <!-- joint between link_5 and link_6 -->
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="iiwa_link_5"/>
    <child link="iiwa_link_6"/>
    <origin rpy="1.570796326794897 0 0" xyz="0 0 0.2155"/>
    <axis xyz="0 0 1"/>
    <limit drake:acceleration="15.72" effort="40" lower="-2.09439510239" upper="2.09439510239" velocity="2.356194490192345"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_6">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0.0006 0.0004"/>
      <mass value="1.8"/>
      <!--1.8 kuka CAD value-->
      <!--1.8 Original Drake URDF value-->
      <inertia ixx="0.0049" ixy="0" ixz="0" iyy="0.0047" iyz="0" izz="0.0036"/>
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.0"/>
      <geometry>
        <cylinder length="0.08" radius="0.06"/>
      </geometry>
    </visual>
  </link>
  <!-- joint between link_6 and link_7 -->
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="iiwa_link_6"/>
    <child link="iiwa_link_7"/>
    <origin rpy="-1.570796326794897 3.141592653589793 0" xyz="0 0.081 0"/>
    <axis xyz="0 0 1"/>
    <limit drake:acceleration="15.72" effort="40" lower="-3.05432619099" upper="3.05432619099" velocity="2.356194490192345"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_7">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.02"/>
      <mass value="1.2"/>
      <!--0.31 kuka CAD value-->
      <!--0.3 Original Drake URDF value-->
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.02"/>
      <geometry>
        <cylinder length="0.05" radius="0.04"/>
      </geometry>
    </visual>
  </link>
  <joint name="iiwa_joint_ee" type="fixed">
    <parent link="iiwa_link_7"/>
    <child link="iiwa_link_ee_kuka"/>
    <origin rpy="3.141592653589793 3.141592653589793 3.141592653589793" xyz="0 0 0.045"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="iiwa_link_ee_kuka">
    </link>
  <joint name="tool0_joint" type="fixed">
    <parent link="iiwa_link_7"/>
    <child link="iiwa_link_ee"/>
    <origin rpy="0 -1.570796326794897 0" xyz="0 0 0.045"/>
  </joint>
  <link name="iiwa_link_ee">
    </link>
  <transmission name="iiwa_tran_1">
    <robotNamespace>/iiwa</robotNamespace>
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="iiwa_joint_1">
      <hardwareInterface>PositionJointInterface</hardwareInterface>
    </joint>
    <actuator name="iiwa_motor_1">
      <hardwareInterface>PositionJointInterface</hardwareInterface>
      <mechanicalReduction>1</mechanicalReduction>
      <drake:gear_ratio value="160.0" />
      <drake:rotor_inertia value="0.0001321" />
    </actuator>
  </transmission>
  <transmission name="iiwa_tran_2">
    <robotNamespace>/iiwa</robotNamespace>
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="iiwa_joint_2">
      <hardwareInterface>PositionJointInterface</hardwareInterface>
    </joint>
    <actuator name="iiwa_motor_2">
      <hardwareInterface>PositionJointInterface</hardwareInterface>
      <mechanicalReduction>1</mechanicalReduction>
      <drake:gear_ratio value="160.0" />
      <drake:rotor_inertia value="0.0001321" />
    </actuator>
  </transmission>
  <transmission name="iiwa_tran_3">
    <robotNamespace>/iiwa</robotNamespace>
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="iiwa_joint_3">
      <hardwareInterface>PositionJointInterface</hardwareInterface>
    </joint>
    <actuator name="iiwa_motor_3">
      <hardwareInterface>PositionJointInterface</hardwareInterface>
      <mechanicalReduction>1</mechanicalReduction>
      <drake:gear_ratio value="160.0" />
      <drake:rotor_inertia value="0.0001321" />
    </actuator>
  </transmission>
  <transmission name="iiwa_tran_4">
    <robotNamespace>/iiwa</robotNamespace>
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="iiwa_joint_4">
      <hardwareInterface>PositionJointInterface</hardwareInterface>
    </joint>
    <actuator name="iiwa_motor_4">
      <hardwareInterface>PositionJointInterface</hardwareInterface>
      <mechanicalReduction>1</mechanicalReduction>
      <drake:gear_ratio value="160.0" />
      <drake:rotor_inertia value="0.0001321" />
    </actuator>
  </transmission>
  <transmission name="iiwa_tran_5">
    <robotNamespace>/iiwa</robotNamespace>
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="iiwa_joint_5">
      <hardwareInterface>PositionJointInterface</hardwareInterface>
    </joint>
    <actuator name="iiwa_motor_5">
      <hardwareInterface>PositionJointInterface</hardwareInterface>
      <mechanicalReduction>1</mechanicalReduction>
      <drake:gear_ratio value="100.0" />
      <drake:rotor_inertia value="0.0001321" />
    </actuator>
  </transmission>
  <transmission name="iiwa_tran_6">
    <robotNamespace>/iiwa</robotNamespace>
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="iiwa_joint_6">
      <hardwareInterface>PositionJointInterface</hardwareInterface>
    </joint>
    <actuator name="iiwa_motor_6">
      <hardwareInterface>PositionJointInterface</hardwareInterface>
      <mechanicalReduction>1</mechanicalReduction>
      <drake:gear_ratio value="160.0" />
      <drake:rotor_inertia value="0.0000454" />
    </actuator>
  </transmission>
  <transmission name="iiwa_tran_7">
    <robotNamespace>/iiwa</robotNamespace>
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="iiwa_joint_7">
      <hardwareInterface>PositionJointInterface</hardwareInterface>
    </joint>
    <actuator name="iiwa_motor_7">
      <hardwareInterface>PositionJointInterface</hardwareInterface>
      <mechanicalReduction>1</mechanicalReduction>
      <drake:gear_ratio value="160.0" />
      <drake:rotor_inertia value="0.0000454" />
    </actuator>
  </transmission>
</robot>

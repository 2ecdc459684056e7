<?xml version="1.0"?>
<!-- A test fixture laid out as a ROS package is installed: share/augtask_fixture/{package.xml,
     urdf, meshes}. Its URDF names its meshes package://augtask_fixture/... (found from where the
     URDF lies: tests/sim/urdf_for_mujoco_test.cc, tests/processes/published_arms_test.sh). -->
<package format="3">
  <name>augtask_fixture</name>
  <version>1.0.0</version>
  <description>augtask test fixture: a two-joint arm with a mimic finger and a COLLADA visual</description>
  <maintainer email="augtask@example.org">augtask</maintainer>
  <license>BSD-3-Clause</license>
</package>

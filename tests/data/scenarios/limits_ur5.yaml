# Universal Robots UR5 with its maker's limits (example-robot-data's ur5_robot.urdf: position,
# velocity); acceleration 15 rad/s² on every joint (a scenario's choice: the URDF has none).
# Six joints, six tool rows: tests/core/joint_limits_test.cc moves the references.
name: limits_ur5
claims: none
description: "UR5 at rest, tool pose held: the joint-limit tests' base"
robot:
  urdf: ../../../.deps/robots/share/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf
  base_link: base_link
  tip_link: tool0
initial_q: [0.0, -1.2, 1.5, -1.9, -1.57, 0.0]
tasks:
  - {component: x, priority: end_effector, reference: {type: constant}}
  - {component: y, priority: end_effector, reference: {type: constant}}
  - {component: z, priority: end_effector, reference: {type: constant}}
  - {component: rx, priority: end_effector, reference: {type: constant}}
  - {component: ry, priority: end_effector, reference: {type: constant}}
  - {component: rz, priority: end_effector, reference: {type: constant}}
solver:
  epsilon: 0.04
  lambda_max: 0.04
  w_min: 0.1
  gain: 50
  period: 0.001
duration: 7.0
plant:
  servo: ideal
  acceleration_limit: 15

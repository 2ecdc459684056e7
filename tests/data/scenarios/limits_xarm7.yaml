# UFactory xArm7 with its maker's limits (example-robot-data's xarm7.urdf: position, velocity);
# acceleration 20 rad/s² on every joint (a scenario's choice: the URDF has none). Tool pose
# and q1 (constraint) held; tests/core/joint_limits_test.cc moves the references.
name: limits_xarm7
claims: none
description: "xArm7 at rest, tool pose and q1 held: the joint-limit tests' base"
robot:
  urdf: ../../../.deps/robots/share/example-robot-data/robots/xarm_description/urdf/xarm7.urdf
  base_link: link_base
  tip_link: link_eef
initial_q: [0.0, -0.3, 0.0, 1.0, 0.0, 1.3, 0.0]
tasks:
  - {component: x, priority: end_effector, reference: {type: constant}}
  - {component: y, priority: end_effector, reference: {type: constant}}
  - {component: z, priority: end_effector, reference: {type: constant}}
  - {component: rx, priority: end_effector, reference: {type: constant}}
  - {component: ry, priority: end_effector, reference: {type: constant}}
  - {component: rz, priority: end_effector, reference: {type: constant}}
  - {component: q1, priority: constraint, reference: {type: constant}, gain: 20}
solver:
  epsilon: 0.04
  lambda_max: 0.04
  w_min: 0.1
  gain: 50
  period: 0.001
duration: 7.0
plant:
  servo: ideal
  acceleration_limit: 20

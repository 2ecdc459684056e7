# Franka Panda with its maker's limits (example-robot-data's panda.urdf: position, velocity; the
# acceleration limits of Franka's datasheet as plant.acceleration_limit). The tool pose and q3
# (constraint) held; tests/core/joint_limits_test.cc drives the references beyond reach and to a
# joint limit, and back.
name: limits_panda
claims: none
description: "Panda at rest, tool pose and q3 held: the joint-limit tests' base"
robot:
  urdf: ../../../.deps/robots/share/example-robot-data/robots/panda_description/urdf/panda.urdf
  base_link: panda_link0
  tip_link: panda_hand_tcp
initial_q: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
tasks:
  - {component: x, priority: end_effector, reference: {type: constant}}
  - {component: y, priority: end_effector, reference: {type: constant}}
  - {component: z, priority: end_effector, reference: {type: constant}}
  - {component: rx, priority: end_effector, reference: {type: constant}}
  - {component: ry, priority: end_effector, reference: {type: constant}}
  - {component: rz, priority: end_effector, reference: {type: constant}}
  - {component: q3, priority: constraint, reference: {type: constant}, gain: 20}
solver:
  epsilon: 0.04
  lambda_max: 0.04
  w_min: 0.1
  gain: 50
  period: 0.001
duration: 7.0
plant:
  servo: ideal
  acceleration_limit: [15, 7.5, 10, 12.5, 15, 20, 20]

# Franka Panda as published (example-robot-data's panda.urdf: its efforts, velocity limits; the
# acceleration limits of Franka's datasheet) on the computed-torque plant: the tool on a 0.15 m
# triangle in x (4 s period; its corners reverse the velocity at once), pose and q3 held.
# tests/processes/computed_torque_limits_test.sh runs it and, with a sine for the triangle, a
# smooth reference (issue 21, (e)).
name: computed_torque_panda_triangle
claims: none
description: "Panda, computed torque with the URDF's efforts: tool triangle in x"
robot:
  urdf: ../../../.deps/robots/share/example-robot-data/robots/panda_description/urdf/panda.urdf
  base_link: panda_link0
  tip_link: panda_hand_tcp
initial_q: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
tasks:
  - {component: x, priority: end_effector, reference: {type: triangle, amplitude: 0.15, period: 4.0}}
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
duration: 8.0
plant:
  servo: computed_torque
  acceleration_limit: [15, 7.5, 10, 12.5, 15, 20, 20]

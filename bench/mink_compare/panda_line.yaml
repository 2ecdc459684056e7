# bench/mink_compare: the Franka Panda with its maker's position and velocity limits
# (example-robot-data's panda.urdf), the tool pose held and q3 held (the constraint), the tool's
# x a line out and back: bench/mink_compare/mink_compare.py sets the line's far end (near the
# edge of reach, and beyond it) and runs augtask and mink on the same reference.
name: mink_compare_panda
claims: none
description: "Panda, tool x out along a line and back, orientation and q3 held (mink comparison)"
robot:
  urdf: ../../.deps/robots/share/example-robot-data/robots/panda_description/urdf/panda.urdf
  base_link: panda_link0
  tip_link: panda_hand_tcp
initial_q: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
tasks:
  - {component: x, priority: end_effector, reference: {type: waypoints, times: [4.0, 8.0, 10.0], values: [0.5, 0.0, 0.0]}}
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
duration: 10.0
plant:
  servo: ideal

# Franka Panda with its maker's limits (as limits_panda.yaml), the tool's pose alone as the task:
# six rows on seven joints, so one direction of joint motion is free. The tool turns -2 rad about
# z and back (the wrist joint q7 towards its lower limit). tests/core/joint_centring_test.cc runs it with and without solver.joint_centring
# (the ablation of docs/design.md "Joint centring").
name: centring_panda
claims: none
description: "Panda, tool pose only (6 rows on 7 joints): the tool turns -2 rad about z and back"
robot:
  urdf: ../../../.deps/robots/share/example-robot-data/robots/panda_description/urdf/panda.urdf
  base_link: panda_link0
  tip_link: panda_hand_tcp
initial_q: [0.5, -0.785, 0.5, -2.0, 0.0, 1.571, 0.785]
tasks:
  - {component: x, priority: end_effector, reference: {type: constant}}
  - {component: y, priority: end_effector, reference: {type: constant}}
  - {component: z, priority: end_effector, reference: {type: constant}}
  - {component: rx, priority: end_effector, reference: {type: constant}}
  - {component: ry, priority: end_effector, reference: {type: constant}}
  - {component: rz, priority: end_effector, reference: {type: waypoints, times: [2.0, 4.0, 5.0], values: [-2.0, 0.0, 0.0]}}
solver:
  epsilon: 0.04
  lambda_max: 0.04
  w_min: 0.1
  gain: 50
  period: 0.001
  joint_centring: 0
duration: 5.0
plant:
  servo: ideal
  acceleration_limit: [15, 7.5, 10, 12.5, 15, 20, 20]

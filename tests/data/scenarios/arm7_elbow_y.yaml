# The worked example's seven-joint arm (examples/own_robot/arm7.urdf: shoulder, elbow, spherical
# wrist) with the elbow as the constraint task: the full tool pose as in arm7_circle.yaml, and
# the y (sideways) coordinate of the elbow point (the origin of link4) held where it starts. The
# elbow's self-motion turns it about the shoulder-wrist line; from this start its height (z)
# and x barely change along that motion (min sigma-hat 0.006 and 0.010: damped throughout), its
# y does (min sigma-hat 0.074). tests/processes/own_robot_arms_test.sh runs it.
name: arm7_elbow_y
claims: none
description: "7-DOF arm: tool circle in x-z, slow turn about z, the elbow held sideways (y of a point on link4) as the constraint"
robot:
  urdf: ../../../examples/own_robot/arm7.urdf
  base_link: base_link
  tip_link: tool0
initial_q: [0.2, 0.6, -0.5, -1.4, 0.7, 0.9, 0.3]
tasks:
  - {component: x, priority: end_effector, reference: {type: circle, plane: [x, z], radius: 0.05, period: 2.0}}
  - {component: y, priority: end_effector, reference: {type: constant}}
  - {component: z, priority: end_effector, reference: {type: circle}}
  - {component: rx, priority: end_effector, reference: {type: rotation}}
  - {component: ry, priority: end_effector, reference: {type: rotation}}
  - {component: rz, priority: end_effector, reference: {type: rotation, axis: [0, 0, 1], rate: 0.2}}
  - {component: y, link: link4, priority: constraint, reference: {type: constant}}
solver:
  epsilon: 0.03
  lambda_max: 0.03
  w_min: 0.1
  gain: 200
  period: 0.001
duration: 4.0
plant:
  servo: ideal
render:
  camera: {lookat: [0.3, 0.0, 0.5], distance: 2.0, azimuth: 120, elevation: -20}

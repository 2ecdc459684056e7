# KUKA iiwa14 as published (tests/data/urdf/iiwa14.urdf, Drake's: its efforts 320 / 176 / 110 /
# 40 N·m, KUKA's velocity limits, and as plant.acceleration_limit the drake:acceleration of its
# <limit> tags) on the computed-torque plant: the tool on a 0.15 m triangle in x (4 s period;
# its corners reverse the velocity at once), pose and the elbow's sideways position held, the
# kind of case issue 21 measured (joint 4 at 2.13x its limit before the controller had limits).
# The controller's velocity limits are 1 % below KUKA's (plant.velocity_limit), a margin for the
# servo: commanded at KUKA's limits themselves, the plant's joint 4 reached 1.0019x its limit
# where its acceleration stops at the limit (docs/validation.md). The test still bounds the
# speeds by the URDF's limits. tests/processes/computed_torque_limits_test.sh runs it and, with
# a sine for the triangle, a smooth reference (issue 21, (e)).
name: computed_torque_iiwa14_triangle
claims: none
description: "iiwa14, computed torque with the URDF's efforts: tool triangle in x"
robot:
  urdf: ../urdf/iiwa14.urdf
  base_link: base
  tip_link: iiwa_link_ee
initial_q: [0.0, 0.6, 0.0, -1.2, 0.0, 0.8, 0.0]
tasks:
  - {component: x, priority: end_effector, reference: {type: triangle, amplitude: 0.15, period: 4.0}}
  - {component: y, priority: end_effector, reference: {type: constant}}
  - {component: z, priority: end_effector, reference: {type: constant}}
  - {component: rx, priority: end_effector, reference: {type: constant}}
  - {component: ry, priority: end_effector, reference: {type: constant}}
  - {component: rz, priority: end_effector, reference: {type: constant}}
  - {component: y, link: iiwa_link_4, priority: constraint, reference: {type: constant}, gain: 20}
solver:
  epsilon: 0.04
  lambda_max: 0.04
  w_min: 0.1
  gain: 50
  period: 0.001
duration: 8.0
plant:
  servo: computed_torque
  velocity_limit: [1.468, 1.468, 1.727, 1.295, 2.246, 2.332, 2.332]  # 0.99x the URDF's, rounded down
  acceleration_limit: [8.57, 8.57, 8.74, 11.36, 12.23, 15.72, 15.72]

# Drake's KUKA iiwa14 (tests/data/urdf/iiwa14.urdf: Drake's kinematics and inertias, meshes
# replaced by cylinders) driven through Drake's iiwa LCM protocol (driver: drake_iiwa:
# IIWA_STATUS in, IIWA_COMMAND out, 200 Hz; docs/real-arm.md). The tool (iiwa_link_ee) on a
# 5 cm circle in the y-z plane every 4 s, its orientation held, and one constraint row: the
# elbow (the origin of iiwa_link_4) held where it starts sideways (y), which fixes the arm's
# self-motion. Gain 100/s (K dt = 0.5): the task error closes well within the servo lag of
# Drake's simulated arm (0.4 mm at gain 100, 2 mm at gain 20: docs/real-arm.md).
# tests/drivers/drake_iiwa_test.sh runs it against Drake's simulated iiwa.
name: iiwa14_circle
claims: none
description: "KUKA iiwa14 over Drake's iiwa LCM protocol: tool circle in y-z, orientation held, elbow y held"
driver: drake_iiwa
robot:
  urdf: ../urdf/iiwa14.urdf
  base_link: base
  tip_link: iiwa_link_ee
initial_q: [0.0, 0.6, 0.0, -1.2, 0.0, 0.8, 0.0]
tasks:
  - {component: x, priority: end_effector, reference: {type: constant}}
  - {component: y, priority: end_effector, reference: {type: circle, plane: [y, z], radius: 0.05, period: 4.0}}
  - {component: z, priority: end_effector, reference: {type: circle}}
  - {component: rx, priority: end_effector, reference: {type: constant}}
  - {component: ry, priority: end_effector, reference: {type: constant}}
  - {component: rz, priority: end_effector, reference: {type: constant}}
  - {component: y, link: iiwa_link_4, priority: constraint, reference: {type: constant}}
solver:
  epsilon: 0.03
  lambda_max: 0.03
  w_min: 0.1
  gain: 100
  period: 0.005
duration: 6.0
render:
  camera: {lookat: [0.4, 0.0, 0.6], distance: 2.2, azimuth: 120, elevation: -15}

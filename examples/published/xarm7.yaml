# The UFactory xArm7 exactly as example-robot-data 6.0.0 ships it (scripts/setup unpacks it into
# .deps/robots/share/example-robot-data): its URDF unmodified (it ends at the flange, link7),
# package:// meshes found from where the URDF lies. Its URDF has no tool link: the end effector
# is a tool frame 10 cm out from the flange (robot.tool). The tool centre draws a 5 cm circle in
# the x-z plane while turning about its own axis (orientation rows in the tool frame), the
# upper-arm roll q3 held as the constraint (docs/own-robot.md).
name: xarm7_circle
claims: none
description: "xArm7 as published, a 10 cm tool: circle in x-z, turning about the tool axis, q3 held"
robot:
  urdf: ../../.deps/robots/share/example-robot-data/robots/xarm_description/urdf/xarm7.urdf
  base_link: link_base
  tip_link: link7
  tool: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}
initial_q: [0.2, -0.3, 0.1, 0.9, 0.1, 1.2, 0.2]
tasks:
  - {component: x, priority: end_effector, reference: {type: circle, plane: [x, z], radius: 0.05, period: 2.0}}
  - {component: y, priority: end_effector, reference: {type: constant}}
  - {component: z, priority: end_effector, reference: {type: circle}}
  - {component: rx, frame: tool, priority: end_effector, reference: {type: rotation}}
  - {component: ry, frame: tool, priority: end_effector, reference: {type: rotation}}
  - {component: rz, frame: tool, priority: end_effector, reference: {type: rotation, axis: [0, 0, 1], rate: 0.5}}
  - {component: q3, priority: constraint, reference: {type: constant}}
solver:
  epsilon: 0.03
  lambda_max: 0.03
  w_min: 0.1
  gain: 200
  period: 0.001
duration: 2.0
plant:
  servo: ideal
bounds: {max_e_pos: 1.0e-4, max_e_rot: 1.0e-4, max_e_constraint: 1.0e-4, max_joint_speed: 3.0}
render:
  camera: {lookat: [0.3, 0.0, 0.4], distance: 1.8, azimuth: 150, elevation: -20}

# The Franka Emika Panda exactly as example-robot-data 6.0.0 ships it (scripts/setup unpacks it
# into .deps/robots/share/example-robot-data): its URDF unmodified, package:// meshes found from
# where the URDF lies, the .dae visuals converted at load, the fingers (one a mimic joint) held
# fixed off the chain. The tool centre point draws a 5 cm circle in the x-z plane with its
# orientation held; the upper-arm roll q3 is the constraint (docs/own-robot.md).
name: panda_circle
claims: none
description: "Franka Panda as published: tool circle in x-z, orientation held, q3 held"
robot:
  urdf: ../../.deps/robots/share/example-robot-data/robots/panda_description/urdf/panda.urdf
  base_link: panda_link0
  tip_link: panda_hand_tcp
initial_q: [0.3, -0.6, 0.2, -2.2, 0.1, 1.7, 0.8]
tasks:
  - {component: x, priority: end_effector, reference: {type: circle, plane: [x, z], radius: 0.05, period: 2.0}}
  - {component: y, priority: end_effector, reference: {type: constant}}
  - {component: z, priority: end_effector, reference: {type: circle}}
  - {component: rx, priority: end_effector, reference: {type: constant}}
  - {component: ry, priority: end_effector, reference: {type: constant}}
  - {component: rz, priority: end_effector, reference: {type: constant}}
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
bounds: {max_e_pos: 1.0e-4, max_e_rot: 1.0e-4, max_e_constraint: 1.0e-4, max_joint_speed: 2.0}
render:
  camera: {lookat: [0.3, 0.0, 0.4], distance: 1.8, azimuth: 150, elevation: -20}

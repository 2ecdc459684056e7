# The Universal Robots UR5 exactly as example-robot-data 6.0.0 ships it (scripts/setup unpacks
# it into .deps/robots/share/example-robot-data): its URDF unmodified, package:// meshes found
# from where the URDF lies, the .dae visuals converted at load. Six joints: the tool position
# and two orientation rows are the end-effector task, the rotation about world z the one-row
# constraint; the tool draws a 5 cm circle in the x-y plane (docs/own-robot.md).
name: ur5_circle
claims: none
description: "UR5 as published: tool circle in x-y, rx and ry held, rz as the constraint"
robot:
  urdf: ../../.deps/robots/share/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf
  base_link: base_link
  tip_link: tool0
initial_q: [0.0, -1.2, 1.4, -1.8, -1.57, 0.3]
tasks:
  - {component: x, priority: end_effector, reference: {type: circle, plane: [x, y], radius: 0.05, period: 2.0}}
  - {component: y, priority: end_effector, reference: {type: circle}}
  - {component: z, priority: end_effector, reference: {type: constant}}
  - {component: rx, priority: end_effector, reference: {type: constant}}
  - {component: ry, priority: end_effector, reference: {type: constant}}
  - {component: rz, priority: constraint, reference: {type: constant}}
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
  camera: {lookat: [0.3, 0.0, 0.3], distance: 1.8, azimuth: 150, elevation: -20}

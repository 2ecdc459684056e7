# Your own robot and task, worked example (docs/own-robot.md): a seven-joint arm's URDF as a
# vendor publishes it (package:// meshes that are not here, Gazebo and transmission tags, no
# <mujoco> block), the tool drawing a 5 cm circle in the x-z plane while turning slowly about z,
# with the upper-arm roll q3 as the constraint task, held where it starts (the elbow q4 would
# not do: with it fixed, shoulder and wrist are two spherical joints a fixed distance apart, and
# the augmented Jacobian is singular everywhere).
name: arm7_circle
claims: none
description: "Own robot: tool circle in x-z, slow turn about z, upper-arm roll held (examples/own_robot)"
robot:
  urdf: arm7.urdf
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
  - {component: q3, priority: constraint, reference: {type: constant}}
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

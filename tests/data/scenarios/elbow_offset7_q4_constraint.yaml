# A seven-joint arm with an elbow offset (tests/data/urdf/elbow_offset7.urdf, the Franka Panda's
# kinematic parameters) with the elbow joint as the constraint task: the full tool pose is the
# end-effector task (a 5 cm circle in the y-z plane, orientation held), the elbow joint q4 held
# where it starts. A finding, checked by tests/processes/own_robot_arms_test.sh: the elbow joint
# is a poor constraint even with the offset. The 0.0825 m offset leaves q4 almost fixed by the
# tool pose: the augmented Jacobian's smallest singular value is 5e-17 at this start (q1 = q3 =
# q5 = 0) and 0.005-0.008 at other poses, below epsilon, so the run is damped throughout and the
# tool misses its circle by about 1 cm. On a shoulder-elbow-spherical-wrist arm
# (examples/own_robot/arm7.urdf) it is exactly singular everywhere. Hold an upper-arm roll joint
# instead (examples/own_robot/arm7_circle.yaml holds q3).
name: elbow_offset7_q4_constraint
claims: none
description: "7-DOF arm with an elbow offset: tool circle in y-z, orientation held, elbow q4 as the constraint"
robot:
  urdf: ../urdf/elbow_offset7.urdf
  base_link: base_link
  tip_link: tool0
initial_q: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
tasks:
  - {component: x, priority: end_effector, reference: {type: constant}}
  - {component: y, priority: end_effector, reference: {type: circle, plane: [y, z], radius: 0.05, period: 2.0}}
  - {component: z, priority: end_effector, reference: {type: circle}}
  - {component: rx, priority: end_effector, reference: {type: constant}}
  - {component: ry, priority: end_effector, reference: {type: constant}}
  - {component: rz, priority: end_effector, reference: {type: constant}}
  - {component: q4, priority: constraint, reference: {type: constant}}
solver:
  epsilon: 0.03
  lambda_max: 0.03
  w_min: 0.1
  gain: 200
  period: 0.001
duration: 2.0
plant:
  servo: ideal

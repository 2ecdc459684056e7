# A six-joint arm (tests/data/urdf/arm6.urdf, the UR5's kinematic parameters) with a one-row
# constraint task: the tool position and two orientation rows are the end-effector task, the
# rotation about world z is the constraint (lower priority). The tool draws a 5 cm circle in the
# x-y plane; every row is held or tracked to 1e-4 (tests/processes/own_robot_arms_test.sh).
name: arm6_rz_constraint
claims: none
description: "6-DOF arm: tool circle in x-y, rx and ry held, rz as a 1-row constraint"
robot:
  urdf: ../urdf/arm6.urdf
  base_link: base_link
  tip_link: tool0
initial_q: [0, -1.2, 1.4, -1.8, -1.57, 0.3]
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

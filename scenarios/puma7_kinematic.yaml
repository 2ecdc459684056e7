# §4.2 of the paper, second case: the seven-joint arm started at a kinematic singularity
# (Figs. 7–8): q = (0, 0, 0, -pi/2, pi/2, 0, 0) has sin q2 = 0 and sin q6 = 0 (shoulder/wrist
# singularity; not artificial since also cos q5 = 0). Same tasks, gains and "saw-tooth" (triangle,
# 0.3 m, 2 s) in y0 as puma7_artificial.yaml; x_C = q3 = 0.
# Paper values: epsilon = lambda_max = 0.03, w_min = 0.1.
name: puma7_kinematic
description: "Seven-joint arm started at a kinematic singularity, saw-tooth in y0 (paper §4.2, Figs. 7-8)"
claims: kinematic_singularity
robot:
  urdf: ../models/puma7.urdf
  base_link: base_link
  tip_link: ee_link
initial_q: [0, 0, 0, -pi/2, pi/2, 0, 0]
tasks:
  - {component: x, priority: end_effector, reference: {type: constant}}
  - {component: y, priority: end_effector, reference: {type: triangle, amplitude: 0.3, period: 2.0}}
  - {component: z, priority: end_effector, reference: {type: constant}}
  - {component: rx, priority: end_effector, reference: {type: constant}}
  - {component: ry, priority: end_effector, reference: {type: constant}}
  - {component: rz, priority: end_effector, reference: {type: constant}}
  - {component: q3, priority: constraint, reference: {type: constant, start: 0}}
solver:
  epsilon: 0.03
  lambda_max: 0.03
  w_min: 0.1
  gain: 200       # K (1/s) for every row: K * period = 0.2
  period: 0.001
  estimator_sweeps: 1
duration: 6.0
timing: lockstep
plant:
  servo: ideal
  kp: [3000, 3000, 2000, 2000, 500, 300, 100]
  kd: [100, 100, 70, 70, 20, 10, 4]
  watchdog: 0.05
lcm:
  url: "udpm://239.255.76.67:7667?ttl=0"
  channel_prefix: "augtask/"
render:
  camera: {lookat: [0.6, 0.0, 0.9], distance: 4.0, azimuth: 135, elevation: -20}

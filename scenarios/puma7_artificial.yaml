# §4.2 of the paper, first case: the seven-joint PUMA-derived arm through an artificial
# singularity (Figs. 5–6). End-effector task: the full pose (x, y, z and orientation about
# x, y, z), constraint task x_C = q3 = 0 (the extra shoulder roll joint).
# Start q = (0, -pi/8, 0, -3pi/8, 0, 0, 0): q6 = 0, the wrist artificial singularity.
# "Saw-tooth" reference in y0: the paper gives neither amplitude nor period; a jump cannot be
# tracked, so we use a triangle wave of amplitude 0.3 m (it leaves the singular region) and
# period 2 s (0.6 m/s); the other components are held constant.
# Paper values: epsilon = lambda_max = 0.03, w_min = 0.1.
name: puma7_artificial
description: "Seven-joint arm, saw-tooth in y0 through the wrist artificial singularity (paper §4.2, Figs. 5-6)"
claims: artificial_singularity
robot:
  urdf: ../models/puma7.urdf
  base_link: base_link
  tip_link: ee_link
initial_q: [0, -pi/8, 0, -3*pi/8, 0, 0, 0]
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

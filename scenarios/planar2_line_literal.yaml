# §4.1 of the paper as it is written: the two-joint planar arm (Figs. 1–3) with the open-loop
# constraint increment dx_C = xdot_C dt (constraint gain 0). Otherwise as planar2_line.yaml.
# End-effector task x_E = x (primary), constraint task x_C = y (secondary); both references are
# straight lines at constant velocity. The paper gives no link lengths, start or speeds; we chose:
#   links 1 m and 1 m (models/planar2.urdf); start q = (0, pi/2): end point at (1, 1) m;
#   velocity 0.2 m/s on both x and y, so the end point heads for (1.8, 1.8) m, out of reach:
#   the arm stretches out (q2 -> 0, the artificial singularity) after about 2.1 s, then keeps
#   tracking x while the y error grows (Fig. 2).
# Paper values: epsilon = lambda_max = 0.01, w_min = 0.1.
name: planar2_line_literal
description: "Two-joint planar arm as the paper writes it: dx_C = xdot_C dt (constraint gain 0), straight line into the artificial singularity (paper §4.1, Figs. 2-3)"
claims: planar_line
robot:
  urdf: ../models/planar2.urdf
  base_link: base_link
  tip_link: ee_link
initial_q: [0, pi/2]
tasks:
  - component: x
    priority: end_effector
    reference: {type: line, velocity: 0.2}
  - component: y
    priority: constraint
    # The paper's literal form: dx_C = xdot_C dt, no feedback on the constraint error
    # (planar2_line.yaml feeds it back with K = 5). Reported beside it (docs/claims.md).
    gain: 0
    reference: {type: line, velocity: 0.2}
solver:
  epsilon: 0.01
  lambda_max: 0.01
  w_min: 0.1
  gain: 200       # K (1/s) of the end-effector row: K * period = 0.2
  period: 0.001   # s
  estimator_sweeps: 1
duration: 4.0     # s
timing: lockstep
plant:
  servo: ideal
  kp: [400, 300]  # N m / rad (pd servo)
  kd: [40, 30]    # N m s / rad
  watchdog: 0.05  # s
lcm:
  url: "udpm://239.255.76.67:7667?ttl=0"
  channel_prefix: "augtask/"
render:
  camera: {lookat: [0.6, 0.6, 0.0], distance: 4.2, azimuth: 90, elevation: -89}

# A live reference (docs/scenario.md "Reference stream"): the worked example's seven-joint arm
# (examples/own_robot) in realtime mode, its tool's x and z taken from reference_t messages that
# examples/python/figure_eight.py publishes (a figure-eight, 10 cm wide, 4 s per loop); y, the
# orientation and the upper-arm roll q3 (the constraint) held where they start.
#   scripts/run examples/python/arm7_figure_eight.yaml --no-render &
#   PYTHONPATH=build/python:build/lcm examples/python/figure_eight.py examples/python/arm7_figure_eight.yaml
name: arm7_figure_eight
claims: none
description: "Own robot, live reference: tool figure-eight in x-z streamed by a Python script"
robot:
  urdf: ../own_robot/arm7.urdf
  base_link: base_link
  tip_link: tool0
initial_q: [0.2, 0.6, -0.5, -1.4, 0.7, 0.9, 0.3]
tasks:
  - {component: x, priority: end_effector, reference: {type: constant}}
  - {component: y, priority: end_effector, reference: {type: constant}}
  - {component: z, priority: end_effector, reference: {type: constant}}
  - {component: rx, priority: end_effector, reference: {type: constant}}
  - {component: ry, priority: end_effector, reference: {type: constant}}
  - {component: rz, priority: end_effector, reference: {type: constant}}
  - {component: q3, priority: constraint, reference: {type: constant}}
reference_stream:
  rows: [x, z]       # the message's value[0] is x, value[1] is z (m, world frame)
  timeout: 0.2       # s without a valid message: stale, hold the target
  extrapolate: 0.05  # s: a message's rates move the target on for at most this long
  max_rate: 0.1      # m/s: the target moves at most this fast; faster rates are rejected
  max_offset: 0.08   # m: values further from the start are rejected
solver:
  epsilon: 0.03
  lambda_max: 0.03
  w_min: 0.1
  gain: 200
  period: 0.001
duration: 10.0
timing: realtime
plant:
  servo: ideal
# Realtime bounds: while the plant misses deadlines the tool stands still and the target moves
# on (at most max_rate), so the error is the longest run of misses times the speed: 3 mm is 30 ms
# of misses at 0.1 m/s. Measured on the shared 2-core machine under a load of ~11: max |e_pos|
# 0.3 to 1.7 mm, the longest miss run 12 ticks (ctest -R reference_stream_figure_eight).
bounds:
  max_e_pos: 3.0e-3        # m
  max_e_rot: 1.0e-2        # rad
  max_e_constraint: 1.0e-2 # rad (q3)
  max_joint_speed: 1.0     # rad/s (the URDF allows 2)
render:
  camera: {lookat: [0.3, 0.0, 0.5], distance: 2.0, azimuth: 120, elevation: -20}

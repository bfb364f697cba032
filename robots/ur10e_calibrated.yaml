# A calibrated UR10e, kinematics only: Universal Robots' nominal DH table for
# the UR10e (d1 0.1807, a2 -0.6127, a3 -0.57155, d4 0.17415, d5 0.11985,
# d6 0.11655 m; twists 90, 0, 0, 90, -90, 0 deg) with every entry moved by
# up to 2e-4 m or 2e-4 rad, the size of the offsets UR's factory calibration
# writes into each arm's calibration file. The offsets are our own
# (uniform, Python's random.seed(10)), not a real arm's. Off the exact
# structure, the closed form comes from the nominal table, polished by
# Newton's method on this one.
name: ur10e_calibrated
description: >-
  UR10e nominal DH table with calibration-sized offsets (up to 2e-4 m and
  2e-4 rad on every entry; synthetic), kinematics only; limits +-360 deg.
convention: standard
units:
  length: m
  angle: deg
gravity: [0, 0, -9.81]
joints:
  - {name: shoulder_pan, type: revolute, alpha: 90.00163643, a: -0.00002844, d: 0.18073124, theta: -0.00673573, home: 0, limits: {min: -360, max: 360}}
  - {name: shoulder_lift, type: revolute, alpha: 0.00718079, a: -0.61257056, d: 0.00006139, theta: -0.00778696, home: -90, limits: {min: -360, max: 360}}
  - {name: elbow, type: revolute, alpha: 0.00047371, a: -0.57161889, d: -0.00010000, theta: 0.01037780, home: 90, limits: {min: -360, max: 360}}
  - {name: wrist_1, type: revolute, alpha: 90.01138025, a: -0.00018218, d: 0.17429406, theta: 0.00236495, home: -90, limits: {min: -360, max: 360}}
  - {name: wrist_2, type: revolute, alpha: -90.00271339, a: -0.00008655, d: 0.11991999, theta: -0.00098936, home: -90, limits: {min: -360, max: 360}}
  - {name: wrist_3, type: revolute, alpha: 0.00425963, a: 0.00006474, d: 0.11640319, theta: 0.00613839, home: 0, limits: {min: -360, max: 360}}

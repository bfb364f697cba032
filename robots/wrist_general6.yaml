# A spherical-wrist arm whose first three axes have no pair parallel or
# meeting (oblique twists and offsets on every link): the three-axes-meeting
# decomposition's general split, where the position problem is a quartic.
# Kinematics only; the numbers are this file's own.
name: wrist_general6
description: >-
  Spherical wrist on an oblique RRR arm (test geometry): standard DH, axes
  4-6 meeting, axes 1-3 in general position.
convention: standard
units:
  length: m
  angle: deg
gravity: [0, 0, -9.81]
joints:
  - {name: j1, type: revolute, alpha: 60, a: 0.1, d: 0.4, theta: 0, home: 0, limits: {min: -180, max: 180}}
  - {name: j2, type: revolute, alpha: -45, a: 0.35, d: 0.05, theta: 10, home: 0, limits: {min: -180, max: 180}}
  - {name: j3, type: revolute, alpha: 70, a: 0.08, d: 0.1, theta: 0, home: 0, limits: {min: -180, max: 180}}
  - {name: j4, type: revolute, alpha: 90, a: 0, d: 0.3, theta: 0, home: 0, limits: {min: -180, max: 180}}
  - {name: j5, type: revolute, alpha: -90, a: 0, d: 0, theta: 0, home: 0, limits: {min: -180, max: 180}}
  - {name: j6, type: revolute, alpha: 0, a: 0, d: 0.08, theta: 0, home: 0, limits: {min: -180, max: 180}}

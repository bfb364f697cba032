# KUKA LBR iiwa 14 R820, kinematics only: standard DH with the link lengths
# of KUKA's specification as tabulated by Faria et al. (2018, "Position-based
# kinematics for 7-DoF serial manipulators with global configuration
# control, joint limit and singularity avoidance", Mech. Mach. Theory 121):
# base to shoulder 0.36 m, shoulder to elbow 0.42 m, elbow to wrist 0.40 m,
# wrist to flange 0.126 m; twists -90, 90, 90, -90, -90, 90, 0 deg; KUKA's
# joint limits (+-170, +-120, +-170, +-120, +-170, +-120, +-175 deg). Axes
# 1-3 meet at the shoulder, 3-5 at the elbow, 5-7 at the wrist; with joint 3
# held the other six have a closed form (ik_free).
name: iiwa14
description: >-
  KUKA LBR iiwa 14 R820, kinematics only: KUKA's link lengths (0.36, 0.42,
  0.40, 0.126 m) and joint limits.
convention: standard
units:
  length: m
  angle: deg
gravity: [0, 0, -9.81]
joints:
  - {name: a1, type: revolute, alpha: -90, a: 0, d: 0.36, theta: 0, home: 0, limits: {min: -170, max: 170}}
  - {name: a2, type: revolute, alpha: 90, a: 0, d: 0, theta: 0, home: 30, limits: {min: -120, max: 120}}
  - {name: a3, type: revolute, alpha: 90, a: 0, d: 0.42, theta: 0, home: 0, limits: {min: -170, max: 170}}
  - {name: a4, type: revolute, alpha: -90, a: 0, d: 0, theta: 0, home: -60, limits: {min: -120, max: 120}}
  - {name: a5, type: revolute, alpha: -90, a: 0, d: 0.40, theta: 0, home: 0, limits: {min: -170, max: 170}}
  - {name: a6, type: revolute, alpha: 90, a: 0, d: 0, theta: 0, home: 60, limits: {min: -120, max: 120}}
  - {name: a7, type: revolute, alpha: 0, a: 0, d: 0.126, theta: 0, home: 0, limits: {min: -175, max: 175}}

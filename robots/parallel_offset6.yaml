# A UR-like arm (three parallel middle axes) whose wrist is not the UR's: a
# 60 degree twist after joint 4 and an offset a5 between axes 5 and 6, so
# neither the UR kernel nor a decoupled wrist applies; the three-parallel
# decomposition solves it through its quartic. Kinematics only; UR5 lengths
# otherwise.
name: parallel_offset6
description: >-
  Three parallel axes with an oblique offset wrist (test geometry): UR5
  lengths, alpha4 = 60 deg, a5 = 0.03 m.
convention: standard
units:
  length: m
  angle: deg
gravity: [0, 0, -9.81]
joints:
  - {name: j1, type: revolute, alpha: 90, a: 0, d: 0.089159, theta: 0, home: 0, limits: {min: -180, max: 180}}
  - {name: j2, type: revolute, alpha: 0, a: -0.425, d: 0, theta: 0, home: 0, limits: {min: -180, max: 180}}
  - {name: j3, type: revolute, alpha: 0, a: -0.39225, d: 0, theta: 0, home: 0, limits: {min: -180, max: 180}}
  - {name: j4, type: revolute, alpha: 60, a: 0, d: 0.10915, theta: 0, home: 0, limits: {min: -180, max: 180}}
  - {name: j5, type: revolute, alpha: -90, a: 0.03, d: 0.09465, theta: 0, home: 0, limits: {min: -180, max: 180}}
  - {name: j6, type: revolute, alpha: 0, a: 0, d: 0.0823, theta: 0, home: 0, limits: {min: -180, max: 180}}

# A six-joint test arm with a spherical shoulder: axes 1, 2 and 3 meet in one
# point (a1 = a2 = d2 = 0), the other three are offset (a3 = 0.05 m,
# a4 = 0.30 m; axes 5 and 6 meet). Not a commercial arm: it stands for the
# class (the mirror image of a spherical wrist), whose closed form dhgen
# solves on the chain read backwards. Limits +-170 deg assumed.
name: shoulder6
description: >-
  Test arm with a spherical shoulder (axes 1-3 meet) and an offset forearm
  and wrist; kinematics only, limits +-170 deg assumed.
convention: standard
units:
  length: m
  angle: deg
gravity: [0, 0, -9.81]
joints:
  - {name: j1, type: revolute, alpha: -90, a: 0, d: 0.35, theta: 0, home: 0, limits: {min: -170, max: 170}}
  - {name: j2, type: revolute, alpha: 90, a: 0, d: 0, theta: 0, home: 0, limits: {min: -170, max: 170}}
  - {name: j3, type: revolute, alpha: -90, a: 0.05, d: 0.40, theta: 0, home: 0, limits: {min: -170, max: 170}}
  - {name: j4, type: revolute, alpha: 90, a: 0.30, d: 0, theta: 0, home: 0, limits: {min: -170, max: 170}}
  - {name: j5, type: revolute, alpha: -90, a: 0, d: 0.10, theta: 0, home: 0, limits: {min: -170, max: 170}}
  - {name: j6, type: revolute, alpha: 0, a: 0, d: 0.12, theta: 0, home: 0, limits: {min: -170, max: 170}}
tool: {alpha: 0, a: 0, d: 0.05, theta: 0}

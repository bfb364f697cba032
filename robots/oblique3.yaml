# A three-joint positioning arm with no two axes parallel or meeting: the
# position problem is a quartic (IK-Geo's SP5 split, the intersection of two
# ellipses), up to 4 solutions. Kinematics only; the numbers are this file's
# own.
name: oblique3
description: >-
  General 3R positioning arm (test geometry): modified DH, oblique twists,
  every link with both an offset and a length, a tool offset.
convention: modified
units:
  length: m
  angle: deg
gravity: [0, 0, -9.81]
joints:
  - name: j1
    type: revolute
    alpha: 0
    a: 0
    d: 0.3
    theta: 0
    home: 0
    limits: {min: -180, max: 180}
  - name: j2
    type: revolute
    alpha: 65
    a: 0.1
    d: 0.05
    theta: 20
    home: 0
    limits: {min: -180, max: 180}
  - name: j3
    type: revolute
    alpha: -50
    a: 0.45
    d: -0.08
    theta: -10
    home: 0
    limits: {min: -180, max: 180}
tool: {alpha: 35, a: 0.35, d: 0.06, theta: 0}

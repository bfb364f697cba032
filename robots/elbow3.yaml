# A spatial three-joint positioning arm of the anthropomorphic kind (the
# first three joints of an industrial 6R: a vertical waist, then shoulder
# and elbow with parallel axes). Axes 2 and 3 parallel: q1 by SP4, q3 by
# SP3, q2 by SP1, up to 4 solutions. Kinematics only; the lengths are this
# file's own.
name: elbow3
description: >-
  Anthropomorphic 3R positioning arm (test geometry): standard DH, waist
  offset and shoulder offset.
convention: standard
units:
  length: m
  angle: deg
gravity: [0, 0, -9.81]
joints:
  - name: waist
    type: revolute
    alpha: 90
    a: 0.15
    d: 0.45
    theta: 0
    home: 0
    limits: {min: -170, max: 170}
  - name: shoulder
    type: revolute
    alpha: 0
    a: 0.6
    d: 0.12
    theta: 90
    home: 0
    limits: {min: -120, max: 120}
  - name: elbow
    type: revolute
    alpha: 0
    a: 0.5
    d: 0
    theta: 0
    home: 0
    limits: {min: -150, max: 150}

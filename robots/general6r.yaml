# A general six-joint revolute arm: twists and offsets chosen with no two
# axes parallel or meeting, so that no subproblem decomposition applies and
# the general 6R solver (Raghavan-Roth elimination, up to 16 solutions) is
# the only closed form. Kinematics only; the numbers are this file's own.
name: general6r
description: >-
  General 6R arm with no special structure (test geometry): standard DH,
  oblique twists, every link with both an offset and a length.
convention: standard
units:
  length: m
  angle: deg
gravity: [0, 0, -9.81]
joints:
  - name: j1
    type: revolute
    alpha: 73
    a: 0.12
    d: 0.35
    theta: 0
    home: 0
    limits: {min: -180, max: 180}
  - name: j2
    type: revolute
    alpha: -38
    a: 0.45
    d: 0.08
    theta: 15
    home: 0
    limits: {min: -180, max: 180}
  - name: j3
    type: revolute
    alpha: 62
    a: 0.07
    d: -0.11
    theta: -30
    home: 0
    limits: {min: -180, max: 180}
  - name: j4
    type: revolute
    alpha: -81
    a: 0.05
    d: 0.38
    theta: 0
    home: 0
    limits: {min: -180, max: 180}
  - name: j5
    type: revolute
    alpha: 57
    a: 0.03
    d: 0.06
    theta: 40
    home: 0
    limits: {min: -180, max: 180}
  - name: j6
    type: revolute
    alpha: -24
    a: 0.02
    d: 0.09
    theta: 0
    home: 0
    limits: {min: -180, max: 180}

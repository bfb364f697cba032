# A Kinova Jaco 2 (six joints, curved wrist) as Robotics Toolbox models it
# (roboticstoolbox-python 1.x, models.DH.Jaco, from Kinova's DH document),
# kinematics only: standard DH, shoulder height 0.2755 m, upper arm 0.41 m,
# the wrist's three axes 60 degrees apart (twists alpha4 = alpha5 = 60 deg)
# with the offsets d4, d5, d6 of Kinova's formulas. Axes 1 and 2 meet, 2 and
# 3 are parallel, 3-4, 4-5 and 5-6 meet pairwise but no three in one point:
# no subproblem decomposition applies, and the general 6R solver is used.
# The toolbox turns joint 1 the other way (theta1 = -q1); here theta1 = q1,
# so q1 differs in sign from Kinova's and the toolbox's.
name: jaco2
description: >-
  Kinova Jaco 2 six-joint curved wrist (Robotics Toolbox models.DH.Jaco):
  standard DH, wrist twists of 60 deg, every joint +-180 deg.
convention: standard
units:
  length: m
  angle: deg
gravity: [0, 0, -9.81]
joints:
  - name: base
    type: revolute
    alpha: 90
    a: 0
    d: 0.2755
    theta: 0
    home: 0
    limits: {min: -180, max: 180}
  - name: shoulder
    type: revolute
    alpha: 180
    a: 0.41
    d: 0
    theta: -90
    home: 0
    limits: {min: -180, max: 180}
  - name: elbow
    type: revolute
    alpha: 90
    a: 0
    d: -0.0098
    theta: 90
    home: 0
    limits: {min: -180, max: 180}
  - name: wrist1
    type: revolute
    alpha: 60
    a: 0
    d: -0.2501971250007892
    theta: 0
    home: 0
    limits: {min: -180, max: 180}
  - name: wrist2
    type: revolute
    alpha: 60
    a: 0
    d: -0.08579425000157839
    theta: -180
    home: 0
    limits: {min: -180, max: 180}
  - name: hand
    type: revolute
    alpha: 180
    a: 0
    d: -0.2115971250007892
    theta: 100
    home: 0
    limits: {min: -180, max: 180}

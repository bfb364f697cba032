# ABB IRB 2400/10, kinematics only: the arm rs-opw-kinematics ships
# (Parameters::irb2400_10: a1 0.100, a2 -0.135, b 0, c1 0.615, c2 0.705,
# c3 0.755, c4 0.085 m, offsets [0, 0, -90, 0, 0, 0] deg), written as a
# standard DH table so that dhgen and rs-opw solve the same arm
# (benches/benches/ik.rs checks fk against rs-opw's forward before timing).
# OPW to DH: joints 2, 3, 5 turn about the OPW frames' y axes, so
# z1 = y (alpha1 = -90), the upper arm c2 along x2 (theta2 offset -90), the
# forearm offset |a2| = 0.135 with x3 = -x (alpha3 = -90; OPW's -90 offset on
# joint 3 and the DH offset of frame 3 cancel), the wrist rows alpha4 = +90,
# alpha5 = -90 and theta6 offset 180 (frame 6 then equals OPW's flange frame).
# Joint limits from ABB's IRB 2400 product specification (axis 1 +-180,
# 2 -100..110, 3 -60..65, 4 +-200, 5 +-120, 6 +-400 deg).
name: irb2400
description: >-
  ABB IRB 2400/10 arm (kinematics only; no inertial data): the OPW parameters
  of rs-opw-kinematics 3.0 (Parameters::irb2400_10) as a standard DH table;
  limits from ABB's product specification.
convention: standard
units:
  length: m
  angle: deg
gravity: [0, 0, -9.81]
joints:
  - name: axis1
    type: revolute
    alpha: -90
    a: 0.100
    d: 0.615
    theta: 0
    home: 0
    limits: {min: -180, max: 180}
  - name: axis2
    type: revolute
    alpha: 0
    a: 0.705
    d: 0
    theta: -90
    home: 0
    limits: {min: -100, max: 110}
  - name: axis3
    type: revolute
    alpha: -90
    a: 0.135
    d: 0
    theta: 0
    home: 0
    limits: {min: -60, max: 65}
  - name: axis4
    type: revolute
    alpha: 90
    a: 0
    d: 0.755
    theta: 0
    home: 0
    limits: {min: -200, max: 200}
  - name: axis5
    type: revolute
    alpha: -90
    a: 0
    d: 0
    theta: 0
    home: 0
    limits: {min: -120, max: 120}
  - name: axis6
    type: revolute
    alpha: 0
    a: 0
    d: 0.085
    theta: 180
    home: 0
    limits: {min: -400, max: 400}

# A CRX-type cobot (FANUC CRX-10iA geometry, an offset wrist), kinematics
# only, in modified DH: upper arm and forearm 0.54 m, the wrist's axes
# meeting pairwise (4-5 and 5-6) at points 0.15 m apart along axis 5, a
# 0.16 m flange. Axes 2 and 3 are parallel and 3-4 meet, but no three
# consecutive axes meet or are parallel: the arm has up to 16 solutions
# (Abbes & Poisson 2024) and takes the general 6R solver. The lengths are
# the published link lengths of the CRX-10iA; the frames and limits are
# this file's, not FANUC's.
name: crx_type
description: >-
  CRX-type offset-wrist cobot (CRX-10iA link lengths): modified DH,
  0.54 m upper arm and forearm, 0.15 m wrist offset, 0.16 m flange.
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
    d: 0
    theta: 0
    home: 0
    limits: {min: -180, max: 180}
  - name: j2
    type: revolute
    alpha: -90
    a: 0
    d: 0
    theta: -90
    home: 0
    limits: {min: -180, max: 180}
  - name: j3
    type: revolute
    alpha: 180
    a: 0.54
    d: 0
    theta: 0
    home: 0
    limits: {min: -180, max: 180}
  - name: j4
    type: revolute
    alpha: -90
    a: 0
    d: -0.54
    theta: 0
    home: 0
    limits: {min: -180, max: 180}
  - name: j5
    type: revolute
    alpha: 90
    a: 0
    d: 0.15
    theta: 0
    home: 0
    limits: {min: -180, max: 180}
  - name: j6
    type: revolute
    alpha: -90
    a: 0
    d: -0.16
    theta: 0
    home: 0
    limits: {min: -180, max: 180}

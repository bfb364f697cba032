# The Stanford arm as Robotics Toolbox models it (Corke, mdl_stanford;
# roboticstoolbox-python 1.x, models.DH.Stanford), kinematics only: standard
# DH, d1 = 0.412 m, d2 = 0.154 m, the prismatic joint 3 with theta3 = -90 deg
# and the 0.0203 m offset a3 on its link, a spherical wrist with d6 = 0, the
# toolbox's joint limits (+-170 deg, wrist pitch +-90 deg, the prism
# 0.3048-1.27 m). Its a3 keeps it off the textbook Stanford table
# (robots/stanford.yaml): the closed form comes from the general
# three-axes-meeting decomposition.
name: stanford_rtb
description: >-
  Stanford arm as in Robotics Toolbox (mdl_stanford): d1 0.412 m, d2 0.154 m,
  prismatic joint 3 with a3 = 0.0203 m, spherical wrist; the toolbox's limits.
convention: standard
units:
  length: m
  angle: deg
gravity: [0, 0, -9.81]
joints:
  - name: waist
    type: revolute
    alpha: -90
    a: 0
    d: 0.412
    theta: 0
    home: 0
    limits: {min: -170, max: 170}
  - name: shoulder
    type: revolute
    alpha: 90
    a: 0
    d: 0.154
    theta: 0
    home: 0
    limits: {min: -170, max: 170}
  - name: boom
    type: prismatic
    alpha: 0
    a: 0.0203
    d: 0
    theta: -90
    home: 0.5
    limits: {min: 0.3048, max: 1.27}
  - name: wrist_roll
    type: revolute
    alpha: -90
    a: 0
    d: 0
    theta: 0
    home: 0
    limits: {min: -170, max: 170}
  - name: wrist_pitch
    type: revolute
    alpha: 90
    a: 0
    d: 0
    theta: 0
    home: 0
    limits: {min: -90, max: 90}
  - name: wrist_yaw
    type: revolute
    alpha: 0
    a: 0
    d: 0
    theta: 0
    home: 0
    limits: {min: -170, max: 170}

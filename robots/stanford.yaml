# The Stanford arm (Scheinman, 1969), kinematics only: the standard DH table
# of Spong, Hutchinson & Vidyasagar, "Robot Modeling and Control" (2006),
# Table 3.4 (RRP arm with a spherical wrist: a_i = 0 everywhere, alpha
# -90, 90, 0, -90, 90, 0 deg), with the dimensions of Paul's Stanford arm as
# in Corke's Robotics Toolbox mdl_stanford: d2 = 0.154 m, d6 = 0.263 m, the
# prism's travel 0.3048-1.2192 m. Corke's model also carries d1 = 0.412 m and
# a 0.0203 m offset on link 3; the textbook table, used here, has neither.
# Revolute limits are not published for the arm: +-170 deg ASSUMED.
name: stanford
description: >-
  Stanford arm, kinematics only: Spong, Hutchinson & Vidyasagar (2006) Table
  3.4 with Paul's dimensions (d2 0.154 m, d6 0.263 m, prismatic joint 3
  0.3048-1.2192 m); revolute limits +-170 deg assumed.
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
    d: 0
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
    a: 0
    d: 0
    theta: 0
    home: 0.5
    limits: {min: 0.3048, max: 1.2192}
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
    limits: {min: -170, max: 170}
  - name: wrist_yaw
    type: revolute
    alpha: 0
    a: 0
    d: 0.263
    theta: 0
    home: 0
    limits: {min: -170, max: 170}

# A five-joint arm with a two-axis wrist: waist, shoulder and elbow (axes 2
# and 3 parallel), then wrist pitch and roll whose axes meet, the tool
# 0.12 m along the roll axis. It reaches a 5-D set of poses (any position,
# a tool axis within the wrist's cone, any roll). Kinematics only; the
# lengths are this file's own.
name: wrist5
description: >-
  Five-joint arm with a pitch-roll wrist (test geometry): standard DH,
  shoulder and wrist offsets.
convention: standard
units:
  length: m
  angle: deg
gravity: [0, 0, -9.81]
joints:
  - name: waist
    type: revolute
    alpha: 90
    a: 0.05
    d: 0.35
    theta: 0
    home: 0
    limits: {min: -170, max: 170}
  - name: shoulder
    type: revolute
    alpha: 0
    a: 0.42
    d: 0.08
    theta: 90
    home: 0
    limits: {min: -120, max: 120}
  - name: elbow
    type: revolute
    alpha: 90
    a: 0.03
    d: 0
    theta: 0
    home: 0
    limits: {min: -150, max: 150}
  - name: pitch
    type: revolute
    alpha: -90
    a: 0
    d: 0.38
    theta: 0
    home: 0
    limits: {min: -120, max: 120}
  - name: roll
    type: revolute
    alpha: 0
    a: 0
    d: 0.12
    theta: 0
    home: 0
    limits: {min: -180, max: 180}

# A pan-tilt head carrying a camera, of the size of the common pan-tilt
# units: a vertical pan axis, a horizontal tilt axis 40 mm above and 20 mm
# in front of it (the axes do not meet), the camera's optical centre 60 mm
# beyond the tilt axis and 30 mm above it. Not planar: the tool origin
# reaches a surface, and the two-joint solver places it there (up to 2
# solutions). Modified DH. Kinematics only; the lengths are this file's own.
name: pan_tilt
description: >-
  Pan-tilt head with offset axes (test geometry): modified DH, tilt axis
  offset from the pan axis, camera centre off the tilt axis.
convention: modified
units:
  length: m
  angle: deg
gravity: [0, 0, -9.81]
joints:
  - name: pan
    type: revolute
    alpha: 0
    a: 0
    d: 0.09
    theta: 0
    home: 0
    limits: {min: -170, max: 170}
  - name: tilt
    type: revolute
    alpha: -90
    a: 0.02
    d: 0.015
    theta: 0
    home: 0
    limits: {min: -90, max: 60}
tool: {alpha: 0, a: 0.06, d: 0.03, theta: 0}

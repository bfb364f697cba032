# Franka Emika Panda, kinematics only: the modified (Craig) DH table of
# Franka's documentation ("Robot and interface specifications", FCI docs),
# also Robotics Toolbox's models.DH.Panda: d1 0.333, d3 0.316, a3 0.0825,
# a4 -0.0825, d5 0.384, a6 0.088, flange 0.107 m along z7 (the hand, 0.1034 m
# further and turned -45 deg about z, is not included). Limits from the same
# specification. Joints 1, 2, 3 meet at the shoulder; with joint 7 held the
# other six have a closed form (ik_free).
name: panda
description: >-
  Franka Emika Panda, kinematics only: Franka's modified DH table and joint
  limits, up to the flange.
convention: modified
units:
  length: m
  angle: deg
gravity: [0, 0, -9.81]
joints:
  - {name: panda_joint1, type: revolute, alpha: 0, a: 0, d: 0.333, theta: 0, home: 0, limits: {min: -166.0031, max: 166.0031}}
  - {name: panda_joint2, type: revolute, alpha: -90, a: 0, d: 0, theta: 0, home: -45, limits: {min: -101.0010, max: 101.0010}}
  - {name: panda_joint3, type: revolute, alpha: 90, a: 0, d: 0.316, theta: 0, home: 0, limits: {min: -166.0031, max: 166.0031}}
  - {name: panda_joint4, type: revolute, alpha: 90, a: 0.0825, d: 0, theta: 0, home: -135, limits: {min: -176.0012, max: -3.9992}}
  - {name: panda_joint5, type: revolute, alpha: -90, a: -0.0825, d: 0.384, theta: 0, home: 0, limits: {min: -166.0031, max: 166.0031}}
  - {name: panda_joint6, type: revolute, alpha: 90, a: 0, d: 0, theta: 0, home: 90, limits: {min: -1.0027, max: 215.0024}}
  - {name: panda_joint7, type: revolute, alpha: 90, a: 0.088, d: 0, theta: 0, home: 45, limits: {min: -166.0031, max: 166.0031}}
tool: {alpha: 0, a: 0, d: 0.107, theta: 0}

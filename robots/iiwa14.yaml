# KUKA LBR iiwa 14 R820, standard DH with the link lengths of KUKA's
# specification as tabulated by Faria et al. (2018, "Position-based
# kinematics for 7-DoF serial manipulators with global configuration
# control, joint limit and singularity avoidance", Mech. Mach. Theory 121):
# base to shoulder 0.36 m, shoulder to elbow 0.42 m, elbow to wrist 0.40 m,
# wrist to flange 0.126 m; twists -90, 90, 90, -90, -90, 90, 0 deg; KUKA's
# joint limits (+-170, +-120, +-170, +-120, +-170, +-120, +-175 deg). Axes
# 1-3 meet at the shoulder, 3-5 at the elbow, 5-7 at the wrist; with joint 3
# held the other six have a closed form (ik_free).
#
# Inertial data: Drake's iiwa14 model, RobotLocomotion/models at commit
# deee02d4d79937e112cb428e638e7ee44d51305f, iiwa_description/sdf/
# iiwa14_no_collision.sdf (the set Drake's own benchmarks use). Each link's
# mass, centre of mass and tensor (about the centre of mass, no products of
# inertia in the source) are moved from the SDF link frame into DH frame i
# by a fixed signed axis permutation and offset (q_DH = q_Drake; checked
# numerically: forward kinematics, D(q) and G(q) of the two models agree to
# 1e-13 at random configurations). The link-7 centre of mass is at z = 0.02 m
# in Drake's link frame, 0.045 m before the flange (iiwa14.xacro's tool0).
# These masses are a nominal model, not an identification: Drake's history
# says they were tuned by hand (6.35, 3.5, 3.5, 3.5, 1.8, 1.2 kg for links
# 2-7, where KUKA's CAD gives 3.95, 3.18, 2.74, 1.69, 1.8, 0.31 kg).
# actuator.inertia is Drake's gear_ratio^2 * rotor_inertia (160^2 * 1.321e-4
# on A1-A4, 100^2 * 1.321e-4 on A5, 160^2 * 4.54e-5 on A6-A7; estimated by
# Drake from the DLR LWR III). Efforts and speeds are the SDF's (KUKA's
# brochure). The source gives no friction.
name: iiwa14
description: >-
  KUKA LBR iiwa 14 R820: KUKA's link lengths (0.36, 0.42, 0.40, 0.126 m) and
  joint limits, Drake's nominal inertial model (hand-tuned masses, estimated
  rotor inertias, no friction).
convention: standard
units:
  length: m
  angle: deg
gravity: [0, 0, -9.81]
joints:
  - name: a1
    type: revolute
    alpha: -90
    a: 0
    d: 0.36
    theta: 0
    home: 0
    limits: {min: -170, max: 170, velocity: 85, effort: 320}
    inertia: {mass: 5.76, com: [0, 0.0825, -0.03], tensor: {xx: 0.033, yy: 0.0123, zz: 0.0333, xy: 0, xz: 0, yz: 0}}
    actuator: {inertia: 3.38176}
  - name: a2
    type: revolute
    alpha: 90
    a: 0
    d: 0
    theta: 0
    home: 30
    limits: {min: -120, max: 120, velocity: 85, effort: 320}
    inertia: {mass: 6.35, com: [-0.0003, 0.042, 0.059], tensor: {xx: 0.0305, yy: 0.0304, zz: 0.011, xy: 0, xz: 0, yz: 0}}
    actuator: {inertia: 3.38176}
  - name: a3
    type: revolute
    alpha: 90
    a: 0
    d: 0.42
    theta: 0
    home: 0
    limits: {min: -170, max: 170, velocity: 100, effort: 176}
    inertia: {mass: 3.5, com: [0, -0.0855, -0.03], tensor: {xx: 0.025, yy: 0.0076, zz: 0.0238, xy: 0, xz: 0, yz: 0}}
    actuator: {inertia: 3.38176}
  - name: a4
    type: revolute
    alpha: -90
    a: 0
    d: 0
    theta: 0
    home: -60
    limits: {min: -120, max: 120, velocity: 75, effort: 176}
    inertia: {mass: 3.5, com: [0, -0.034, 0.067], tensor: {xx: 0.017, yy: 0.0164, zz: 0.006, xy: 0, xz: 0, yz: 0}}
    actuator: {inertia: 3.38176}
  - name: a5
    type: revolute
    alpha: -90
    a: 0
    d: 0.40
    theta: 0
    home: 0
    limits: {min: -170, max: 170, velocity: 130, effort: 110}
    inertia: {mass: 3.5, com: [-0.0001, 0.1395, -0.021], tensor: {xx: 0.01, yy: 0.00449, zz: 0.0087, xy: 0, xz: 0, yz: 0}}
    actuator: {inertia: 1.321}
  - name: a6
    type: revolute
    alpha: 90
    a: 0
    d: 0
    theta: 0
    home: 60
    limits: {min: -120, max: 120, velocity: 135, effort: 40}
    inertia: {mass: 1.8, com: [0, 0.0004, 0.0006], tensor: {xx: 0.0049, yy: 0.0036, zz: 0.0047, xy: 0, xz: 0, yz: 0}}
    actuator: {inertia: 1.16224}
  - name: a7
    type: revolute
    alpha: 0
    a: 0
    d: 0.126
    theta: 0
    home: 0
    limits: {min: -175, max: 175, velocity: 135, effort: 40}
    inertia: {mass: 1.2, com: [0, 0, -0.025], tensor: {xx: 0.001, yy: 0.001, zz: 0.001, xy: 0, xz: 0, yz: 0}}
    actuator: {inertia: 1.16224}

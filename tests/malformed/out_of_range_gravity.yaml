# expect-line: 8
# why: gravity of 1e308 m/s^2 is beyond the bound on gravity (1e3 m/s^2)
name: twolink
convention: standard
units:
  length: m
  angle: deg
gravity: [0, 0, -1e308]
joints:
  - name: j1
    type: revolute
    alpha: 90
    a: 0
    d: 0.3
    theta: 0
    home: 0
    limits:
      min: -90
      max: 90
      velocity: 60
      effort: 100
    inertia:
      mass: 5
      com: [0, 0, 0.1]
      tensor: {xx: 0.1, yy: 0.1, zz: 0.05, xy: 0, xz: 0, yz: 0}
    actuator:
      inertia: 0.01
      viscous: 0.5
      coulomb: 0.2
  - name: j2
    type: revolute
    alpha: 0
    a: 0.5
    d: 0
    theta: 0
    home: 0
    limits:
      min: -90
      max: 90
      velocity: 60
      effort: 50
    inertia:
      mass: 3
      com: [-0.25, 0, 0]
      tensor: {xx: 0.01, yy: 0.08, zz: 0.08, xy: 0, xz: 0, yz: 0}
    actuator:
      inertia: 0.01
      viscous: 0.3
      coulomb: 0.1
tool: {alpha: 0, a: 0, d: 0.1, theta: 0}

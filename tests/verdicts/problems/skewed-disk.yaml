# yaml-language-server: $schema=../../../src/fbdcheck/fbd.schema.json
title: Skewed, off-centre disk on a shaft spinning at a constant rate, in two bearings (3D)
# The shaft (frame S) turns by phi = Omega*t about the horizontal x axis; the disk's plane is
# tilted by the small angle beta about S's z axis, and its centre C is a distance e off the
# axis. Bearing A (at the origin) takes thrust, B (at x = a + b) only radial load; the motor
# couple Mx keeps the rate constant.
given: {m: kg, R: m, a: m, b: m, e: m, g: m/s^2, Omega: rad/s, beta: rad}
coordinates: {phi: rad}
constraints:
  - phi = Omega*t
frames:
  S: {rotations: [[x, phi]]}
  D: {parent: S, rotations: [[z, beta]]}
points:
  A: [0, 0, 0]
  B: [a + b, 0, 0]
  C: {from: A, in: S, components: [a, e, 0]}
bodies:
  disk: {mass: m, center: C, frame: D, inertia: [m*R^2/2, m*R^2/4, m*R^2/4]}
forces:
  bearingA: {body: disk, at: A, vector: [Ax, Ay, Az]}
  bearingB: {body: disk, at: B, vector: [0, By, Bz]}
couples:
  motor: {body: disk, moment: [Mx, 0, 0]}
gravity: [0, 0, -g]
unknowns: [Ax, Ay, Az, By, Bz, Mx]
moments: {disk: B}
equations:
  - Ax = 0
answers:
  Ax: 0
  By: 0     # wrong: the tilt and the offset load the bearings as the shaft turns
  Mx: e*g*m*cos(Omega*t)

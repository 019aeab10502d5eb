# yaml-language-server: $schema=../../../src/fbdcheck/fbd.schema.json
title: Skewed, off-centre disk on a shaft spun up by a known torque, in two bearings (3D)
# As skewed-disk.yaml, but the shaft angle phi is free and the motor's couple tau is given:
# phi'' is an unknown of the moment equations, which couple it to the bearing loads.
given: {m: kg, R: m, a: m, b: m, e: m, g: m/s^2, tau: N*m, beta: rad}
coordinates: {phi: rad}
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
  motor: {body: disk, moment: [tau, 0, 0]}
gravity: [0, 0, -g]
unknowns: [Ax, Ay, Az, By, Bz]
moments: {disk: A}
equations:
  - Ax = 0
answers:
  By: 0
  Bz: 0

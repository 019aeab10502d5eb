# yaml-language-server: $schema=../../../src/fbdcheck/fbd.schema.json
title: Governor arm pinned to a vertical shaft spinning at a constant rate (3D)
# The shaft frame S turns at Omega about the vertical z; the arm (a uniform rod of length L)
# turns by theta about S's y axis at the hinge O, theta measured from the downward shaft.
# The pin force and the hinge's couple are in the arm's frame B (no couple about the hinge).
given: {m: kg, L: m, g: m/s^2, Omega: rad/s}
coordinates: {theta: rad}
frames:
  S: {rotations: [[z, Omega*t]]}
  B: {parent: S, rotations: [[y, theta]]}
points:
  O: [0, 0, 0]
  C: {from: O, in: B, components: [0, 0, -L/2]}
bodies:
  arm: {mass: m, center: C, frame: B, inertia: [m*L^2/12, m*L^2/12, 0]}
forces:
  pin: {body: arm, at: O, vector: {in: B, components: [Ox, Oy, Oz]}}
couples:
  hinge: {body: arm, moment: {in: B, components: [Mx, 0, Mz]}}
gravity: [0, 0, -g]
unknowns: [Ox, Oy, Oz, Mx, Mz]
moments: {arm: O}
equations:
  # about the hinge: I_O*theta'' = (centrifugal) - (weight)
  - m*L^2/3*theta'' = m*L^2/3*Omega^2*sin(theta)*cos(theta) - m*g*L/2*sin(theta)
answers:
  theta'': Omega^2*sin(theta)*cos(theta) - 3*g/(2*L)*sin(theta)
  Oz: m*(L*Omega^2*sin(theta)^2 + L*theta'^2 + 2*g*cos(theta))/2
  Oy: -m*L*Omega*cos(theta)*theta'
  Mx: -2/3*m*L^2*Omega*cos(theta)*theta'

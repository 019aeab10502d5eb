# yaml-language-server: $schema=../../../src/fbdcheck/fbd.schema.json
title: Governor arm hinged to a shaft spun at a constant rate
# The shaft's frame S turns at Omega about the vertical z. The arm, a uniform rod of length
# L, is hinged at O on the axis about S's y axis; theta is its angle from the downward
# vertical, in S's x-z plane. The hinge carries a force and moments about B's x and z.
given: {m: kg, L: m, g: m/s^2, Omega: rad/s}
coordinates: {theta: rad}
frames:
  S: {rotations: [[z, Omega*t]]}
  B: {parent: S, rotations: [[y, -theta]]}
points:
  O: [0, 0, 0]
  C: {from: O, in: B, components: [0, 0, -L/2]}
bodies:
  arm: {mass: m, center: C, frame: B, inertia: [m*L^2/12, m*L^2/12, 0]}
forces:
  hinge: {body: arm, at: O, vector: {in: S, components: [Ox, Oy, Oz]}}
couples:
  hinge_moment: {body: arm, moment: {in: B, components: [M1, 0, M3]}}
gravity: [0, 0, -g]
unknowns: [Ox, Oy, Oz, M1, M3]
moments: {arm: O}
equations:
  - m*L^2/3*theta'' = -m*g*L/2*sin(theta) + m*L^2/3*Omega^2*sin(theta)*cos(theta)

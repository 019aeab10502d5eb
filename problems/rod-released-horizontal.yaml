# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Uniform rod pinned at one end, released from rest in the horizontal position
# theta from the downward vertical; at release theta = pi/2 and theta' = 0.
given: {m: kg, L: m, g: m/s^2}
coordinates: {theta: rad}
points:
  O: [0, 0]
  C: [L/2*sin(theta), -L/2*cos(theta)]
bodies:
  rod: {mass: m, center: C, inertia: m*L^2/12, angle: theta}
forces:
  pin: {body: rod, at: O, vector: [Ox, Oy]}
  weight: {body: rod, at: C, vector: [0, -m*g]}
unknowns: [Ox, Oy]
moments: {rod: O}
instant: {theta: pi/2, "theta'": 0}
equations:
  - Ox = 0                         # no centripetal force at rest
  - Oy - m*g = m*L/2*theta''
  - -m*g*L/2 = m*L^2/3*theta''
answers:
  theta'': -3*g/(2*L)
  Oy: m*g/4

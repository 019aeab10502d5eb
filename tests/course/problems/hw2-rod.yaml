# yaml-language-server: $schema=fbd.schema.json
title: Uniform rod pinned at one end, swinging in a vertical plane
# theta from the downward vertical, counter-clockwise.
given: {m: kg, L: m, g: m/s^2}
coordinates: {theta: rad}
points:
  O: [0, 0]
  C: [L/2*sin(theta), -L/2*cos(theta)]
bodies:
  rod: {mass: m, center: C, inertia: m*L^2/12, angle: theta}
forces:
  pin: {body: rod, at: O, vector: [Ox, Oy]}
gravity: [0, -g]
unknowns: [Ox, Oy]
moments: {rod: O}
equations:
  - Ox = m*L/2*(cos(theta)*theta'' - sin(theta)*theta'^2)
  - Oy - m*g = m*L/2*(sin(theta)*theta'' + cos(theta)*theta'^2)
  - -m*g*L/2*sin(theta) = m*L^2/3*theta''
answers:
  theta'': -3*g*sin(theta)/(2*L)

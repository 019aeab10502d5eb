# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: A uniform rod swinging about one end, linearized about the bottom
# linearize: the equations are judged to first order about theta = 0 (the full equation
# and its small-angle form are both right), and the natural frequency and the period are
# checked exactly.
given: {m: kg, g: m/s^2, L: m}
coordinates: {theta: rad}
points:
  O: [0, 0]
  C: [L/2*sin(theta), -L/2*cos(theta)]
bodies:
  rod: {mass: m, center: C, inertia: m*L^2/12, angle: theta}
gravity: [0, -g]
forces:
  pin: {body: rod, at: O, vector: [Ox, Oy]}
unknowns: [Ox, Oy]
moments: {rod: O}
linearize: {about: {theta: 0}}
equations:
  - m*L^2/3*theta'' = -m*g*L/2*theta       # I_O = m*L^2/3, sin(theta) ~ theta
  - Ox = m*L/2*theta''
  - Oy = m*g
answers:
  omega_n: sqrt(3*g/(2*L))
  period: 2*pi*sqrt(2*L/(3*g))

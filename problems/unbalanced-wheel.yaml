# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Unbalanced wheel rolling without slipping (moments about the contact point)
# Geometric centre O at (R*theta, R); the mass centre C sits a distance e from O.
# sum of moments about the contact point = I_P*alpha fails here: it misses m*R*e*sin(theta)*theta'^2.
given: {m: kg, R: m, e: m, J: kg*m^2, g: m/s^2}
coordinates: {theta: rad}
points:
  O: [R*theta, R]
  C: [R*theta + e*sin(theta), R + e*cos(theta)]
  P: [R*theta, 0]
bodies:
  wheel: {mass: m, center: C, inertia: J, angle: -theta, draw: {shape: disk, size: R, at: O}}
forces:
  normal:   {body: wheel, at: P, vector: [0, N]}
  friction: {body: wheel, at: P, vector: [F, 0]}
gravity: [0, -g]
unknowns: [N, F]
moments: {wheel: P}
equations:
  - F = m*(R*theta'' + e*cos(theta)*theta'' - e*sin(theta)*theta'^2)
  - N - m*g = -m*e*(sin(theta)*theta'' + cos(theta)*theta'^2)
  # about P by sum M_P = I_C*alpha + m*r_PC x a_C, which holds about any point
  - m*g*e*sin(theta) = (J + m*(R^2 + e^2 + 2*R*e*cos(theta)))*theta'' - m*R*e*sin(theta)*theta'^2
draw: {e: 0.4}   # the picture: the centre of mass inside the rim (e < R)
lint: {disable: [no-answers]}   # its accelerations have no short closed form to ask for

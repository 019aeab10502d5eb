# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Ladder sliding on a frictionless wall and floor (moments about the ICR)
# theta is the angle between the ladder and the floor; A on the floor, B on the wall.
given: {m: kg, L: m, g: m/s^2}
coordinates: {theta: rad}
points:
  C: [L/2*cos(theta), L/2*sin(theta)]
  A: [L*cos(theta), 0]
  B: [0, L*sin(theta)]
bodies:
  ladder: {mass: m, center: C, inertia: m*L^2/12, angle: pi - theta}
forces:
  floor: {body: ladder, at: A, vector: [0, NA]}
  wall:  {body: ladder, at: B, vector: [NB, 0]}
gravity: [0, -g]
unknowns: [NA, NB]
moments: {ladder: ICR}       # where the normals at A and B meet: (L*cos(theta), L*sin(theta))
equations:
  - NB = m*L/2*(-sin(theta)*theta'' - cos(theta)*theta'^2)
  - NA - m*g = m*L/2*(cos(theta)*theta'' - sin(theta)*theta'^2)
  - m*g*L/2*cos(theta) = -m*L^2/3*theta''     # sum M_ICR = I_ICR*alpha holds: |r_ICR,C| = L/2 stays constant
answers:
  theta'': -3*g*cos(theta)/(2*L)

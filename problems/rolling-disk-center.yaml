# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Uniform disk rolling without slipping down an incline (moments about C)
given: {m: kg, R: m, g: m/s^2, beta: rad}
coordinates: {x: m, theta: rad}
points:
  C: [x, R]
  P: [x, 0]
bodies:
  disk: {mass: m, center: C, inertia: m*R^2/2, angle: -theta}
forces:
  normal:   {body: disk, at: P, vector: [0, N]}
  friction: {body: disk, at: P, vector: [-F, 0]}
gravity: [g*sin(beta), -g*cos(beta)]
unknowns: [N, F]
constraints:
  - x = R*theta
moments: {disk: C}
equations:
  - m*x'' = m*g*sin(beta) - F
  - N - m*g*cos(beta) = 0
  - 1/2*m*R^2*theta'' = F*R
  - x'' = R*theta''
answers:
  theta'': 2*g*sin(beta)/(3*R)
  N: m*g*cos(beta)

# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Uniform disk rolling without slipping down an incline (moments about the ICR)
# Axes along and normal to the incline; x measured down the slope.
given: {m: kg, R: m, g: m/s^2, beta: rad}
coordinates: {x: m, theta: rad}
points:
  C: [x, R]
  P: [x, 0]
bodies:
  disk: {mass: m, center: C, inertia: m*R^2/2, angle: -theta}
forces:
  weight:   {body: disk, at: C, vector: [m*g*sin(beta), -m*g*cos(beta)]}
  normal:   {body: disk, at: P, vector: [0, N]}
  friction: {body: disk, at: P, vector: [-F, 0]}
unknowns: [N, F]
constraints:
  - x = R*theta
moments: {disk: ICR}
equations:
  - m*x'' = m*g*sin(beta) - F
  - N = m*g*cos(beta)
  - 3/2*m*R^2*theta'' = m*g*R*sin(beta)
answers:
  x'': 2/3*g*sin(beta)
  F: m*g*sin(beta)/3

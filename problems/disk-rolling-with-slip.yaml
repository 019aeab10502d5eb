# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Disk launched sliding on a rough floor (rolling with slip)
# The contact point slides forward (x' > R*theta'), so kinetic friction mu*N acts backwards.
given: {m: kg, R: m, g: m/s^2, mu: 1}
coordinates: {x: m, theta: rad}
points:
  C: [x, R]
  P: [x, 0]
bodies:
  disk: {mass: m, center: C, inertia: m*R^2/2, angle: -theta}
forces:
  normal:   {body: disk, at: P, vector: [0, N]}
  friction: {body: disk, at: P, friction: {mu: mu, normal: N, slip: [1, 0]}}
gravity: [0, -g]
unknowns: [N]
moments: {disk: C}
equations:
  - m*x'' = -mu*N
  - N = m*g
  - 1/2*m*R^2*theta'' = mu*N*R
answers:
  x'': -mu*g
  theta'': 2*mu*g/R

# yaml-language-server: $schema=../../../src/fbdcheck/fbd.schema.json
title: Disk launched sliding without spin (the centre moves with the slip of the contact point)
given: {m: kg, R: m, g: m/s^2, mu: 1, v0: m/s}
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
initial: {"x'": v0, "theta'": 0}
equations:
  - m*x'' = -mu*N
  - N = m*g
  - 1/2*m*R^2*theta'' = mu*N*R

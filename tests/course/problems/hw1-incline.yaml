# yaml-language-server: $schema=fbd.schema.json
title: Block sliding down a rough incline (kinetic friction)
# Axes along and normal to the incline; the block slides down (x' > 0).
given: {m: kg, g: m/s^2, beta: rad, mu: 1}
coordinates: {x: m}
points:
  C: [x, 0]
bodies:
  block: {mass: m, center: C}
forces:
  weight:   {body: block, vector: [m*g*sin(beta), -m*g*cos(beta)]}
  normal:   {body: block, vector: [0, N]}
  friction: {body: block, vector: [-mu*N, 0]}
unknowns: [N]
equations:
  - m*x'' = m*g*sin(beta) - mu*N
  - N = m*g*cos(beta)
answers:
  x'': g*(sin(beta) - mu*cos(beta))

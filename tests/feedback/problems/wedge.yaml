# yaml-language-server: $schema=../../../src/fbdcheck/fbd.schema.json
title: Block sliding down a smooth wedge that is free to slide on a smooth floor
# X: the wedge's position; s: how far the block has slid down the incline (angle beta).
given: {m: kg, M: kg, g: m/s^2, beta: rad}
coordinates: {X: m, s: m}
points:
  W: [X, 0]
  B: [X + s*cos(beta), -s*sin(beta)]
bodies:
  block: {mass: m, center: B}
  wedge: {mass: M, center: W}
forces:
  contact: {between: [block, wedge], at: B, vector: [N*sin(beta), N*cos(beta)]}
  floor: {body: wedge, vector: [0, Nf]}
gravity: [0, -g]
unknowns: [N, Nf]
contacts:
  slope: {between: [block, wedge], at: B, kind: slider, normal: [sin(beta), cos(beta)]}
equations:
  - m*(X'' + s''*cos(beta)) = N*sin(beta)
  - -m*s''*sin(beta) = N*cos(beta) - m*g
  - M*X'' = -N*sin(beta)
  - Nf = M*g + N*cos(beta)

# yaml-language-server: $schema=../../../src/fbdcheck/fbd.schema.json
title: Block sliding down a smooth incline that is fixed (the wedge's support, fixed)
given: {m: kg, g: m/s^2, beta: rad}
coordinates: {s: m}
points:
  B: [s*cos(beta), -s*sin(beta)]
bodies:
  block: {mass: m, center: B}
forces:
  normal: {body: block, vector: [N*sin(beta), N*cos(beta)]}
gravity: [0, -g]
unknowns: [N]
contacts:
  slope: {body: block, at: B, kind: slider, normal: [sin(beta), cos(beta)]}
equations:
  - m*s''*cos(beta) = N*sin(beta)
  - -m*s''*sin(beta) = N*cos(beta) - m*g

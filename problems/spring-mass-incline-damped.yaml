# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Block on a smooth incline, held by a spring and a damper anchored up the slope
# x: distance of the block from the anchor O, measured down the slope (x > 0).
given: {m: kg, k: N/m, c: N*s/m, l0: m, g: m/s^2, beta: rad}
coordinates: {x: m}
points:
  O: [0, 0]
  B: [x, 0]
bodies:
  block: {mass: m, center: B}
forces:
  normal: {body: block, vector: [0, N]}
springs:
  mount: {body: block, at: B, anchor: O, stiffness: k, natural_length: l0, damping: c, length: x}
gravity: [g*sin(beta), -g*cos(beta)]
unknowns: [N]
equations:
  - m*x'' = m*g*sin(beta) - k*(x - l0) - c*x'
  - N = m*g*cos(beta)
answers:
  x'': g*sin(beta) - k*(x - l0)/m - c*x'/m

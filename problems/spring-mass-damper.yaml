# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: A block on a smooth floor held by a spring and a dashpot
# x: the spring's length; at rest it is l0 (the equilibrium linearized about).
given: {m: kg, k: N/m, c: N*s/m, l0: m, g: m/s^2}
coordinates: {x: m}
points:
  O: [0, 0]
  B: [x, 0]
bodies:
  block: {mass: m, center: B}
springs:
  mount: {body: block, at: B, anchor: O, stiffness: k, natural_length: l0, damping: c, length: x}
forces:
  floor: {body: block, vector: [0, N]}
gravity: [0, -g]
unknowns: [N]
linearize: {about: {x: l0}}
equations:
  - m*x'' + c*x' + k*(x - l0) = 0
  - N = m*g
answers:
  omega_n: sqrt(k/m)
  zeta: c/(2*sqrt(k*m))

# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Two equal masses between three equal springs (two degrees of freedom)
# x1, x2: the positions of the blocks; the walls are at 0 and 3*l, the springs' natural
# length is l, so the equilibrium is x1 = l, x2 = 2*l. The modes: in phase (k/m) and
# against each other (3*k/m).
given: {m: kg, k: N/m, l: m}
coordinates: {x1: m, x2: m}
points:
  O: [0, 0]
  W: [3*l, 0]
  B1: [x1, 0]
  B2: [x2, 0]
bodies:
  block1: {mass: m, center: B1}
  block2: {mass: m, center: B2}
springs:
  left: {body: block1, at: B1, anchor: O, stiffness: k, natural_length: l, length: x1}
  middle: {between: [block1, block2], at: [B1, B2], stiffness: k, natural_length: l, length: x2 - x1}
  right: {body: block2, at: B2, anchor: W, stiffness: k, natural_length: l, length: 3*l - x2}
unknowns: []
linearize: {about: {x1: l, x2: 2*l}}
equations:
  - m*x1'' = -k*(x1 - l) + k*(x2 - x1 - l)
  - m*x2'' = -k*(x2 - x1 - l) + k*(3*l - x2 - l)
answers:
  omega_1: sqrt(k/m)
  omega_2: sqrt(3*k/m)
  M_11: m
  K_11: 2*k
  K_12: -k

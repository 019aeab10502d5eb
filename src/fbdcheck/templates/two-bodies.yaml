# yaml-language-server: $schema={schema}
title: Block on a smooth table pulled by a hanging block (a light string over a light pulley)
# Two particles, one free-body diagram each; the string's tension T acts on both.
# x: how far block 1 has moved right; y: how far block 2 has dropped.
given: {m1: kg, m2: kg, g: m/s^2, d: m}
coordinates: {x: m, y: m}
points:
  C1: [x, 0]
  C2: [d, -y]
bodies:
  block1: {mass: m1, center: C1}
  block2: {mass: m2, center: C2}
forces:
  pull:  {body: block1, vector: [T, 0]}
  table: {body: block1, vector: [0, N]}
  lift:  {body: block2, vector: [0, T]}
gravity: [0, -g]
unknowns: [T, N]
constraints:
  - y = x                  # the string does not stretch
equations:
  - m1*x'' = T
  - N = m1*g
  - m2*y'' = m2*g - T
answers:
  x'': m2*g/(m1 + m2)
  T: m1*m2*g/(m1 + m2)

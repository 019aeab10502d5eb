# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Atwood machine with a massive pulley (the string does not slip)
# y1, y2: how far each block has dropped; the pulley (a uniform disk) turns by theta.
given: {m1: kg, m2: kg, M: kg, r: m, g: m/s^2}
coordinates: {y1: m, y2: m, theta: rad}
points:
  O:  [0, 0]
  A:  [-r, 0]          # where the left strand leaves the pulley
  B:  [r, 0]
  C1: [-r, -y1]
  C2: [r, -y2]
bodies:
  block1: {mass: m1, center: C1}
  block2: {mass: m2, center: C2}
  pulley: {mass: M, center: O, inertia: M*r^2/2, angle: theta}
forces:
  strand1_on_block: {body: block1, at: C1, vector: [0, T1]}
  strand1_on_pulley: {body: pulley, at: A, vector: [0, -T1]}
  strand2_on_block: {body: block2, at: C2, vector: [0, T2]}
  strand2_on_pulley: {body: pulley, at: B, vector: [0, -T2]}
  axle: {body: pulley, at: O, vector: [Ox, Oy]}
gravity: [0, -g]
unknowns: [T1, T2, Ox, Oy]
contacts:
  rope: {kind: string, between: [block1, block2], at: [C1, C2], over: [A, B], lengths: [y1, y2]}
constraints:
  - y2 = -y1           # inextensible string (checked against the contact)
  - y1 = r*theta       # no slip on the pulley
moments: {pulley: O}
equations:
  - m1*y1'' = m1*g - T1
  - m2*y2'' = m2*g - T2
  - r*T1 - r*T2 = M*r^2/2*theta''
  - Ox = 0
  - Oy = M*g + T1 + T2
answers:
  y1'': (m1 - m2)*g/(m1 + m2 + M/2)

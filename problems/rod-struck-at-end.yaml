# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: A rod at rest on a smooth table, struck at one end (impulse and momentum)
# impact: the forces are the impulses over the instant; the velocities after are unknowns.
given: {m: kg, L: m, J: N*s}
points:
  C: [0, 0]
  A: [0, L/2]      # the struck end
bodies:
  rod: {mass: m, center: C, inertia: m*L^2/12}
impact:
  after: {rod: {velocity: [vx, vy], omega: w}}   # before: at rest
forces:
  blow: {body: rod, at: A, vector: [J, 0]}
unknowns: [vx, vy, w]
equations:
  - m*vx = J
  - m*vy = 0
  - m*L^2/12*w = -J*L/2            # about the centre: the blow's moment is -J*L/2
answers:
  w: -6*J/(m*L)
  vx: J/m

# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Disk rolling without slipping on a plank that slides on a frictionless floor
# A known horizontal force P pulls the plank; x is the disk's centre, X the plank's.
given: {m: kg, M: kg, R: m, h: m, g: m/s^2, P: N}
coordinates: {x: m, theta: rad, X: m}
points:
  C: [x, R]
  Q: [x, 0]            # the contact point, on top of the plank
  B: [X, -h]           # the plank's centre of mass
bodies:
  disk:  {mass: m, center: C, inertia: m*R^2/2, angle: -theta}
  plank: {mass: M, center: B}
forces:
  contact: {between: [disk, plank], at: Q, vector: [F, N]}
  pull:    {body: plank, vector: [P, 0]}
  floor:   {body: plank, vector: [0, Nf]}
gravity: [0, -g]
unknowns: [F, N, Nf]
contacts:
  grip: {between: [disk, plank], at: Q, kind: rolling}   # the two contact points move together
constraints:
  - x' - R*theta' = X'     # what the contact gives (checked against it)
moments: {disk: C}
equations:
  - m*x'' = F
  - N = m*g
  - 1/2*m*R^2*theta'' = -F*R
  - M*X'' = P - F
  - Nf = M*g + N
answers:
  X'': 3*P/(3*M + m)

# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: A five-member truss by the method of joints (statics)
given:
  P: N             # the load hung at B
points:
  A: [0, 0]
  B: [4, 0]
  C: [8, 0]
  D: [4, 3]
bodies: {A: {}, B: {}, C: {}, D: {}}   # the joints: each a particle at the point of its name
members:                               # two-force members, tension positive
  AB: {between: [A, B], force: F_AB}
  BC: {between: [B, C], force: F_BC}
  AD: {between: [A, D], force: F_AD}
  CD: {between: [C, D], force: F_CD}
  BD: {between: [B, D], force: F_BD}
forces:
  load: {body: B, vector: [0, -P]}
  pin: {body: A, vector: [Ax, Ay]}
  roller: {body: C, vector: [0, Cy]}
unknowns: [Ax, Ay, Cy, F_AB, F_BC, F_AD, F_CD, F_BD]
equations:
  - Ax + F_AB + 4/5*F_AD = 0          # joint A
  - Ay + 3/5*F_AD = 0
  - F_BC - F_AB = 0                   # joint B
  - F_BD = P
  - -F_BC - 4/5*F_CD = 0              # joint C
  - Cy + 3/5*F_CD = 0
  - -4/5*F_AD + 4/5*F_CD = 0          # joint D
  - -3/5*F_AD - 3/5*F_CD - F_BD = 0
answers:
  F_AB: 2/3*P
  F_AD: -5/6*P                        # compression
  F_BD: P

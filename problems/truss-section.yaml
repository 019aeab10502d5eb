# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: The same truss by the method of sections (statics)
given:
  P: N
points:
  A: [0, 0]
  B: [4, 0]
  C: [8, 0]
  D: [4, 3]
bodies: {A: {}, B: {}, C: {}, D: {}}
members:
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
  # the whole truss
  - Ax = 0
  - Cy*8 = P*4                        # moments about A
  - Ay + Cy = P
  # the section through AD, BD and BC: the part holding joints A and B
  - Ax + 4/5*F_AD + F_BC = 0
  - Ay + 3/5*F_AD + F_BD = P
  - -4*Ay - 12/5*F_AD = 0             # moments about B
  # joints A and C, for the members the section leaves out
  - Ax + F_AB + 4/5*F_AD = 0
  - Cy + 3/5*F_CD = 0
answers:
  F_BC: 2/3*P
  F_AD: -5/6*P
  F_BD: P

# yaml-language-server: $schema={schema}
title: A three-member truss by the method of joints
# Statics. The joints are bodies (massless, each a particle at the point of its name);
# the members are two-force members, their forces tension positive.
given: {P: N}
points:
  A: [0, 0]
  B: [8, 0]
  C: [4, 3]
bodies: {A: {}, B: {}, C: {}}
members:
  AB: {between: [A, B], force: F_AB}
  AC: {between: [A, C], force: F_AC}
  BC: {between: [B, C], force: F_BC}
forces:
  load: {body: C, vector: [0, -P]}
  pin: {body: A, vector: [Ax, Ay]}
  roller: {body: B, vector: [0, By]}
unknowns: [Ax, Ay, By, F_AB, F_AC, F_BC]
equations:
  - Ax + F_AB + 4/5*F_AC = 0          # joint A
  - Ay + 3/5*F_AC = 0
  - -F_AB - 4/5*F_BC = 0              # joint B
  - By + 3/5*F_BC = 0
  - -4/5*F_AC + 4/5*F_BC = 0          # joint C
  - -3/5*F_AC - 3/5*F_BC = P
answers:
  F_AB: 2/3*P
  F_AC: -5/6*P                        # compression

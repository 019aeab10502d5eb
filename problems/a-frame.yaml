# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: An A-frame with a crossbar, loaded at its apex (statics, a frame)
given:
  P: N
points:
  A: [0, 0]        # left foot, pinned to the floor
  B: [4, 0]        # right foot, on a smooth floor
  C: [2, 4]        # the apex pin
  D: [1, 2]        # the crossbar's ends
  E: [3, 2]
bodies:
  left: {}         # massless legs: rigid bodies in equilibrium
  right: {}
members:
  bar: {between: [left, right], at: [D, E], force: T}   # a two-force member, tension T
forces:
  load: {body: left, at: C, vector: [0, -P]}
  pin: {body: left, at: A, vector: [Ax, Ay]}
  floor: {body: right, at: B, vector: [0, By]}
  apex: {between: [right, left], at: C, vector: [Cx, Cy]}  # on right; on left, opposite
unknowns: [Ax, Ay, By, Cx, Cy, T]
moments: {left: A, right: C}
equations:
  - Ax - Cx + T = 0                   # left leg
  - Ay - Cy = P
  - 4*Cx - 2*Cy - 2*T - 2*P = 0       # left leg, moments about A
  - Cx - T = 0                        # right leg
  - By + Cy = 0
  - 2*By - 2*T = 0                    # right leg, moments about C
answers:
  By: P/2
  T: P/2
  Cy: -P/2

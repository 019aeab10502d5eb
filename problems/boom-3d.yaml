# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: A boom held by a ball joint and two cables (3D statics)
dimension: 3
given:
  W: N             # the load at the boom's tip
points:
  O: [0, 0, 0]     # the ball joint
  A: [6, 0, 0]     # the tip
  B: [0, 3, 2]     # the cables' anchors on the wall
  C: [0, -3, 2]
bodies:
  boom: {}         # massless; the moment about its own axis is 0 = 0 and is not counted
forces:
  load: {body: boom, at: A, vector: [0, 0, -W]}
  ball: {body: boom, at: O, vector: [Ox, Oy, Oz]}
  cable_B: {body: boom, at: A, vector: [-6/7*TB, 3/7*TB, 2/7*TB]}   # along AB, |AB| = 7
  cable_C: {body: boom, at: A, vector: [-6/7*TC, -3/7*TC, 2/7*TC]}
unknowns: [Ox, Oy, Oz, TB, TC]
moments: {boom: O}
equations:
  - Ox = 6/7*(TB + TC)
  - Oy = 3/7*(TC - TB)
  - Oz + 2/7*(TB + TC) = W
  - 6*(2/7*(TB + TC) - W) = 0         # moments about O, along y
  - 6*3/7*(TB - TC) = 0               # moments about O, along z
answers:
  TB: 7/4*W
  Oz: 0

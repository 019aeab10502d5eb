# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Simply supported beam under a linearly varying load (statics)
given:
  w0: N/m          # the load's intensity at B
  L: m
points:
  A: [0, 0]
  B: [L, 0]
bodies:
  beam: {}         # massless rigid body: no mass, inertia or angle in statics
forces:
  load: {body: beam, distributed: {from: A, to: B, per_length: [0, -w0*s/L]}}
  pin: {body: beam, at: A, vector: [Ax, Ay]}
  roller: {body: beam, at: B, vector: [0, By]}
unknowns: [Ax, Ay, By]
moments: {beam: A}
equations:
  - Ax = 0
  - Ay + By = w0*L/2
  - By*L = w0*L/2*(2*L/3)    # the resultant w0*L/2 acts two thirds of the way to B
answers:
  By: w0*L/3
  Ay: w0*L/6

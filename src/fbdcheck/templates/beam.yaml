# yaml-language-server: $schema={schema}
title: Simply supported beam with a point load and a uniform load
# Statics: no coordinates, so every body is in equilibrium. The beam needs no mass,
# inertia or angle: it is a massless rigid body with three equations in the plane.
given: {P: N, w: N/m, L: m, a: m}
points:
  A: [0, 0]        # the pin
  B: [L, 0]        # the roller
  D: [a, 0]        # where P acts
bodies:
  beam: {}
forces:
  point_load: {body: beam, at: D, vector: [0, -P]}
  uniform: {body: beam, distributed: {from: A, to: B, per_length: [0, -w]}}
  pin: {body: beam, at: A, vector: [Ax, Ay]}
  roller: {body: beam, at: B, vector: [0, By]}
unknowns: [Ax, Ay, By]
moments: {beam: A}
equations:
  - Ax = 0
  - Ay + By = P + w*L
  - By*L = P*a + w*L*L/2          # the uniform load's resultant w*L acts at the middle
answers:
  By: P*a/L + w*L/2

# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: A rolling ball hits a step and pivots about its edge (angular momentum about K)
# The step's edge K is at angle beta from the ball's lowest point: cos(beta) = (R - h)/R.
# Before: rolling to the right, omega = -v0/R. After: turning about K (no rebound, no slip).
given: {m: kg, R: m, v0: m/s, beta: rad}
points:
  C: [0, R]
  K: [R*sin(beta), R - R*cos(beta)]
bodies:
  ball: {mass: m, center: C, inertia: 2/5*m*R^2}
impact:
  before: {ball: {velocity: [v0, 0], omega: -v0/R}}
  after: {ball: {velocity: [-w*R*cos(beta), -w*R*sin(beta)], omega: w}}   # v_C = w × (C - K)
forces:
  edge: {body: ball, at: K, vector: [Kx, Ky]}
unknowns: [w, Kx, Ky]
moments: {ball: K}
equations:
  - 7/5*m*R^2*w = -m*R*v0*(2/5 + cos(beta))   # H_K after = H_K before: the edge's impulse has no moment about K
  - Kx = m*(-w*R*cos(beta) - v0)
  - Ky = -m*w*R*sin(beta)
answers:
  w: -v0*(2 + 5*cos(beta))/(7*R)

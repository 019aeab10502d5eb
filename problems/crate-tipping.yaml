# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: A crate pushed until it tips (statics; it tips before it slips when b/(2*H) < mu_s)
given:
  m: kg
  b: m             # width
  h: m             # height
  H: m             # height of the push
  g: m/s^2
points:
  G: [0, h/2]
  Q: [-b/2, H]     # where the push acts
  K: [b/2, 0]      # the front corner: at impending tipping the floor acts only there
bodies:
  crate: {mass: m, center: G}         # rigid: in statics it needs no inertia
gravity: [0, -g]
forces:
  push: {body: crate, at: Q, vector: [P, 0]}
  normal: {body: crate, at: K, vector: [0, N]}
  friction: {body: crate, at: K, vector: [-F, 0]}   # below its maximum: slip is not impending
unknowns: [P, N, F]
moments: {crate: K}
equations:
  - P = F
  - N = m*g
  - P*H = m*g*b/2
answers:
  P: m*g*b/(2*H)

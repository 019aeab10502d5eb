# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: A crate pushed sideways — does it tip or slip? (where the floor pushes is unknown)
# The floor's normal force acts at an unknown distance xN from below the centre. For a
# push P, equilibrium gives xN = H*P/(m*g): the crate tips when xN reaches b/2 (at
# P = m*g*b/(2*H)) and slips when F = P reaches mu_s*N (at P = mu_s*m*g) — whichever
# comes first. The product N*xN in the moment equation is handled exactly.
given: {m: kg, b: m, h: m, H: m, g: m/s^2, P: N}
points:
  G: [0, h/2]
  Q: [-b/2, H]     # where the push acts
  K: [xN, 0]       # where the floor's resultant acts, an unknown within [-b/2, b/2]
bodies:
  crate: {mass: m, center: G}
gravity: [0, -g]
forces:
  push: {body: crate, at: Q, vector: [P, 0]}
  normal: {body: crate, at: K, vector: [0, N]}
  friction: {body: crate, at: K, vector: [-F, 0]}   # below its maximum mu_s*N
unknowns: [N, F, xN]
equations:
  - F = P
  - N = m*g
  - N*xN = h/2*F + (H - h/2)*P      # moments about G
answers:
  xN: H*P/(m*g)

# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: How far up a ladder can a person climb before it slips? (statics, impending slip)
given:
  m: kg            # the ladder
  W: N             # the person's weight
  L: m
  beta: rad        # the ladder's angle with the floor
  mu_s: 1          # static friction at the floor; the wall is smooth
  g: m/s^2
points:
  A: [L*cos(beta), 0]                 # the foot
  B: [0, L*sin(beta)]                 # the top, against the wall
  G: [L/2*cos(beta), L/2*sin(beta)]
  H: [(L - d)*cos(beta), d*sin(beta)] # the person, a distance d up from the foot
bodies:
  ladder: {mass: m, center: G}
gravity: [0, -g]
forces:
  person: {body: ladder, at: H, vector: [0, -W]}
  floor: {body: ladder, at: A, vector: [0, N_A]}
  friction: {body: ladder, at: A, friction: {mu: mu_s, normal: N_A, slip: [1, 0]}}  # slip impending: F = mu_s*N_A
  wall: {body: ladder, at: B, vector: [N_B, 0]}
unknowns: [N_A, N_B, d]
moments: {ladder: A}
equations:
  - N_B = mu_s*N_A
  - N_A = m*g + W
  - N_B*L*sin(beta) = m*g*L/2*cos(beta) + W*d*cos(beta)
answers:
  N_A: m*g + W
  d: (mu_s*(m*g + W)*L*sin(beta) - m*g*L/2*cos(beta))/(W*cos(beta))

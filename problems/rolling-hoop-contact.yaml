# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Thin hoop rolling without slipping down an incline (moments about the contact point)
given: {m: kg, R: m, g: m/s^2, beta: rad}
coordinates: {x: m, theta: rad}
points:
  C: [x, R]
  P: [x, 0]
bodies:
  hoop: {mass: m, center: C, inertia: m*R^2, angle: -theta}
forces:
  weight:   {body: hoop, at: C, vector: [m*g*sin(beta), -m*g*cos(beta)]}
  normal:   {body: hoop, at: P, vector: [0, N]}
  friction: {body: hoop, at: P, vector: [-F, 0]}
unknowns: [N, F]
constraints:
  - x' = R*theta'          # rolling without slipping, at velocity level
moments: {hoop: P}
equations:
  - m*x'' = m*g*sin(beta) - F
  - N = m*g*cos(beta)
  - 2*m*R^2*theta'' = m*g*R*sin(beta)      # I_P = I_C + m*R^2 (sum M_P = I_P*alpha holds here)
answers:
  x'': g*sin(beta)/2
  F: m*g*sin(beta)/2

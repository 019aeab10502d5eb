# yaml-language-server: $schema={schema}
title: Uniform disk rolling without slipping down an incline
# A rigid body: inertia about its centre and an angle (counter-clockwise). Rolling to
# the right turns it clockwise, so its angle is -theta when x = R*theta.
given: {m: kg, R: m, g: m/s^2, beta: rad}
coordinates: {x: m, theta: rad}
points:
  C: [x, R]
  P: [x, 0]
bodies:
  disk: {mass: m, center: C, inertia: m*R^2/2, angle: -theta}
forces:
  normal:   {body: disk, at: P, vector: [0, N]}
  friction: {body: disk, at: P, vector: [-F, 0]}
gravity: [g*sin(beta), -g*cos(beta)]
unknowns: [N, F]
constraints:
  - x = R*theta
moments: {disk: C}       # or P, or ICR: the one formula ΣM_Q = I_C·α + m·r_QC × a_C judges it
equations:
  - m*x'' = m*g*sin(beta) - F
  - N = m*g*cos(beta)
  - 1/2*m*R^2*theta'' = F*R
answers:
  x'': 2/3*g*sin(beta)

# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Falling chimney pivoting about its base, released from rest upright
# theta from the upward vertical, the chimney falling clockwise; the base reaction is
# resolved along the chimney (Nr, outwards from the base) and across it (Nt, along e_theta).
given: {m: kg, L: m, g: m/s^2}
coordinates: {theta: rad}
points:
  O: [0, 0]
  C: [L/2*sin(theta), L/2*cos(theta)]
bodies:
  chimney: {mass: m, center: C, inertia: m*L^2/12, angle: -theta}
forces:
  base: {body: chimney, at: O, vector: [Nr*sin(theta) + Nt*cos(theta), Nr*cos(theta) - Nt*sin(theta)]}
gravity: [0, -g]
unknowns: [Nr, Nt]
moments: {chimney: O}
initial: {theta: 0, "theta'": 0}
equations:
  - m*L^2/3*theta'' = m*g*L/2*sin(theta)
  - Nr - m*g*cos(theta) = -m*L/2*theta'^2
  - Nt + m*g*sin(theta) = m*L/2*theta''
  # T + V = const from rest upright (T = ½m v_C² + ½I_C ω², V = m g h)
  - m*L^2/6*theta'^2 + m*g*L/2*cos(theta) = m*g*L/2
answers:
  theta'': 3*g/(2*L)*sin(theta)
  # theta'^2 = 3*g/L*(1 - cos(theta)) from the energy: right on the trajectory from rest
  Nr: m*g*(5*cos(theta) - 3)/2
  Nt: -m*g*sin(theta)/4

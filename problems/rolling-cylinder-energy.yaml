# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Cylinder released from rest on an incline — the energy method
# x down the slope; released at x = 0 (theta = 0) from rest.
given: {m: kg, R: m, g: m/s^2, beta: rad}
coordinates: {x: m, theta: rad}
points:
  C: [x, R]
  P: [x, 0]
bodies:
  cylinder: {mass: m, center: C, inertia: m*R^2/2, angle: -theta}
forces:
  normal:   {body: cylinder, at: P, vector: [0, N]}
  friction: {body: cylinder, at: P, vector: [-F, 0]}
gravity: [g*sin(beta), -g*cos(beta)]
unknowns: [N, F]
constraints:
  - x = R*theta
initial: {theta: 0, "theta'": 0}
equations:
  # T + V = const (T = ½m v_C² + ½I_C ω², V = m g h): friction at a rolling contact does no work
  - 1/2*m*x'^2 + 1/2*(m*R^2/2)*theta'^2 - m*g*sin(beta)*x = 0
  - N = m*g*cos(beta)
  - m*x'' = m*g*sin(beta) - F
answers:
  x'': 2/3*g*sin(beta)
  F: m*g*sin(beta)/3

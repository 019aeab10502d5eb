# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Wheel driven by a motor torque, rolling without slipping on level ground
given: {m: kg, R: m, g: m/s^2, tau: N*m}
coordinates: {x: m, theta: rad}
points:
  C: [x, R]
  P: [x, 0]
bodies:
  wheel: {mass: m, center: C, inertia: m*R^2/2, angle: -theta}
forces:
  normal:   {body: wheel, at: P, vector: [0, N]}
  friction: {body: wheel, at: P, vector: [F, 0]}
couples:
  motor: {body: wheel, moment: -tau}     # drives the wheel clockwise, so it rolls to the right
gravity: [0, -g]
unknowns: [N, F]
constraints:
  - x = R*theta
moments: {wheel: C}
equations:
  - F = m*x''
  - N = m*g
  - 1/2*m*R^2*theta'' = tau - F*R
answers:
  theta'': 2*tau/(3*m*R^2)
  F: 2*tau/(3*R)

# yaml-language-server: $schema=../../../src/fbdcheck/fbd.schema.json
title: Billiard ball struck above the centre (topspin), sliding on the cloth
# x: the centre; theta: the turning, clockwise (rolling forward is x' = R*theta').
# Struck with topspin, it spins faster than it rolls: the contact point slips backwards,
# so kinetic friction pushes the ball forwards although the ball moves forwards.
given: {m: kg, R: m, g: m/s^2, mu: 1, v0: m/s}
coordinates: {x: m, theta: rad}
points:
  C: [x, R]
  P: [x, 0]
bodies:
  ball: {mass: m, center: C, inertia: 2/5*m*R^2, angle: -theta}
forces:
  normal:   {body: ball, at: P, vector: [0, N]}
  friction: {body: ball, at: P, friction: {mu: mu, normal: N, slip: [-1, 0]}}
gravity: [0, -g]
unknowns: [N]
moments: {ball: C}
initial: {"x'": v0, "theta'": 7/5*v0/R}   # just after the cue (topspin: R*theta' > x')
equations:
  - m*x'' = mu*N
  - N = m*g
  - 2/5*m*R^2*theta'' = -mu*N*R

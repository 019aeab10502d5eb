# yaml-language-server: $schema={schema}
title: Block sliding down a rough incline
# A particle: a body with a mass and a centre, no inertia. Axes along and normal to the
# incline, x down the slope; the block slides down (x' > 0), so friction points up it.
given: {m: kg, g: m/s^2, beta: rad, mu: 1}
coordinates: {x: m}
points:
  C: [x, 0]
bodies:
  block: {mass: m, center: C}
forces:
  weight:   {body: block, vector: [m*g*sin(beta), -m*g*cos(beta)]}
  normal:   {body: block, vector: [0, N]}
  friction: {body: block, vector: [-mu*N, 0]}
unknowns: [N]
equations:
  - m*x'' = m*g*sin(beta) - mu*N
  - N = m*g*cos(beta)
answers:
  x'': g*(sin(beta) - mu*cos(beta))

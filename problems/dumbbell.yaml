# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: The dumbbell — two point masses on a light rod, pushed at one end
# Masses m at P and Q, a distance 2*l apart; C is the midpoint; no gravity.
# A known force of magnitude f pushes P perpendicular to the rod.
given: {m: kg, l: m, f: N}
coordinates: {x: m, y: m, theta: rad}
points:
  C: [x, y]
  P: [x + l*cos(theta), y + l*sin(theta)]
  Q: [x - l*cos(theta), y - l*sin(theta)]
bodies:
  dumbbell: {mass: 2*m, center: C, inertia: 2*m*l^2, angle: theta, draw: {shape: rod}}
forces:
  push: {body: dumbbell, at: P, vector: [-f*sin(theta), f*cos(theta)]}
moments: {dumbbell: C}
equations:
  - 2*m*x'' = -f*sin(theta)        # sum F = m*a_C, the two masses together
  - 2*m*y'' = f*cos(theta)
  - 2*m*l^2*theta'' = f*l          # sum M_C = I_C*alpha, I_C = 2*m*l^2
answers:
  theta'': f/(2*m*l)

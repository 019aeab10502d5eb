# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Yo-yo falling as its string unwinds from a fixed ceiling
# y is the drop of the centre; the string leaves the left of the rim at P, vertically.
given: {m: kg, r: m, g: m/s^2}
coordinates: {y: m, theta: rad}
points:
  C: [0, -y]
  P: [-r, -y]
bodies:
  yoyo: {mass: m, center: C, inertia: m*r^2/2, angle: -theta}
forces:
  string: {body: yoyo, at: P, vector: [0, T]}
gravity: [0, -g]
unknowns: [T]
contacts:
  string: {body: yoyo, at: P, kind: rolling}   # where the string leaves, the rim is at rest
constraints:
  - y' = r*theta'       # what the contact gives; fbdcheck checks it against the geometry
moments: {yoyo: C}
equations:
  - m*y'' = m*g - T
  - 1/2*m*r^2*theta'' = T*r
answers:
  y'': 2/3*g
  T: m*g/3

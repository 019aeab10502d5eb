title: Block driven by a light crank
given: {m: kg, L: m, g: m/s^2, P: N}
coordinates: {theta: rad}
points: {B: [L*sin(theta), 0]}
bodies: {block: {mass: m, center: B}}
forces:
  push:   {body: block, vector: [P, 0]}
  ground: {body: block, vector: [0, N]}
gravity: [0, -g]
unknowns: [N]
equations:
  - P = m*L*(cos(theta)*theta'' - sin(theta)*theta'^2)
  - N = m*g

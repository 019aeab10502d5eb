title: A speck pushed hard — parameters from 1e-30 to 1e30 in one equation
given:
  m: {unit: kg, value: 1e-30}
  P: {unit: N, value: 1e30}
  c: {unit: N*s/m, value: 1.0e-12}
coordinates: {x: m}
points: {C: [x, 0]}
bodies: {speck: {mass: m, center: C}}
forces:
  push: {body: speck, vector: [P - c*x', 0]}
equations:
  - m*x'' = P - c*x'
  - 1e30*m*x'' = 1e30*(P - c*x')
  - m*x''/P = 1 - c*x'/P

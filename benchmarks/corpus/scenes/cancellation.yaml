title: Two masses M and m glued together — cancellation
given:
  M: {unit: kg, value: 1e12}
  m: {unit: kg, value: 1e-12}
  F: {unit: N, value: 1}
coordinates: {x: m}
points: {C: [x, 0]}
bodies: {pair: {mass: M + m, center: C}}
forces:
  push: {body: pair, vector: [F, 0]}
equations:
  - (M + m)*x'' = F
  - (M + m)*x'' - M*x'' = F - M*x''

# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Torque-free axisymmetric body (Euler's equations in body-frame speeds)
given: {m: kg, A: kg*m^2, C3: kg*m^2}
coordinates: {psi: rad, theta: rad, phi: rad}
frames:
  B: {rotations: [[z, psi], [x, theta], [z, phi]]}     # 3-1-3 Euler angles
speeds:
  w1: psi'*sin(theta)*sin(phi) + theta'*cos(phi)
  w2: psi'*sin(theta)*cos(phi) - theta'*sin(phi)
  w3: psi'*cos(theta) + phi'
points:
  G: [0, 0, 0]
bodies:
  body: {mass: m, center: G, frame: B, inertia: [A, A, C3]}
equations:
  - A*w1' + (C3 - A)*w2*w3 = 0
  - A*w2' + (A - C3)*w3*w1 = 0
  - C3*w3' = 0
lint: {disable: [no-answers]}   # its accelerations have no short closed form to ask for

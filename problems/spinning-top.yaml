# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Heavy symmetric top on a fixed tip (Euler's equations about the tip)
# 3-1-3 Euler angles: precession psi, nutation theta, spin phi. The centre of mass C is a
# distance l up the symmetry axis from the tip O; A0 and C3 are moments of inertia about O.
given: {m: kg, l: m, g: m/s^2, A0: kg*m^2, C3: kg*m^2}
coordinates: {psi: rad, theta: rad, phi: rad}
frames:
  B: {rotations: [[z, psi], [x, theta], [z, phi]]}
speeds:
  w1: psi'*sin(theta)*sin(phi) + theta'*cos(phi)
  w2: psi'*sin(theta)*cos(phi) - theta'*sin(phi)
  w3: psi'*cos(theta) + phi'
points:
  O: [0, 0, 0]
  C: {from: O, in: B, components: [0, 0, l]}
bodies:
  top: {mass: m, center: C, frame: B, inertia: [A0, A0, C3], about: O}
forces:
  tip: {body: top, at: O, vector: [Rx, Ry, Rz]}
gravity: [0, 0, -g]
unknowns: [Rx, Ry, Rz]
moments: {top: O}
equations:
  # about the fixed tip, in body components: I_O*w' + w x (I_O*w) = r_OC x W
  - A0*w1' + (C3 - A0)*w2*w3 = m*g*l*sin(theta)*cos(phi)
  - A0*w2' + (A0 - C3)*w3*w1 = -m*g*l*sin(theta)*sin(phi)
  - C3*w3' = 0
  # the tip reaction from the centre's acceleration, C = l*(sin(psi)*sin(theta), -cos(psi)*sin(theta), cos(theta))
  - Rx = m*l*((cos(psi)*psi'' - sin(psi)*psi'^2)*sin(theta) + 2*cos(psi)*cos(theta)*psi'*theta' + sin(psi)*(cos(theta)*theta'' - sin(theta)*theta'^2))
  - Ry = m*l*((sin(psi)*psi'' + cos(psi)*psi'^2)*sin(theta) + 2*sin(psi)*cos(theta)*psi'*theta' - cos(psi)*(cos(theta)*theta'' - sin(theta)*theta'^2))
  - Rz - m*g = m*l*(-sin(theta)*theta'' - cos(theta)*theta'^2)
lint: {disable: [no-answers]}   # its accelerations have no short closed form to ask for

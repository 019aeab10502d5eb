# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Coin rolling without slipping on a horizontal table (3D)
# Heading psi about the vertical, lean theta about the heading frame's x axis, spin phi about
# the coin's axis (the lean frame's y axis). The centre is at height R*cos(theta) above the
# contact point P; the rolling contact makes x' and y' follow from the angle rates.
given: {m: kg, R: m, g: m/s^2}
coordinates: {x: m, y: m, psi: rad, theta: rad, phi: rad}
frames:
  A: {rotations: [[z, psi]]}
  L: {parent: A, rotations: [[x, theta]]}
  B: {parent: L, rotations: [[y, phi]]}
points:
  C: [x, y, R*cos(theta)]
  P: {from: C, in: L, components: [0, 0, -R]}
bodies:
  coin: {mass: m, center: C, frame: B, inertia: [m*R^2/4, m*R^2/2, m*R^2/4]}
forces:
  table: {body: coin, at: P, vector: [Fx, Fy, Fz]}
gravity: [0, 0, -g]
unknowns: [Fx, Fy, Fz]
contacts:
  table: {body: coin, at: P, kind: rolling}
moments: {coin: C}
equations:
  - Fx = m*x''
  - Fy = m*y''
  - Fz - m*g = m*R*(-sin(theta)*theta'' - cos(theta)*theta'^2)
  # Euler's equations in the lean frame L (the coin is axisymmetric): I*w' + Omega_L x (I*w) = r_CP x F
  - m*R^2/4*theta'' + m*R^2/4*psi'^2*sin(theta)*cos(theta) - m*R^2/2*psi'*cos(theta)*(psi'*sin(theta) + phi') = R*(-sin(psi)*cos(theta)*Fx + cos(psi)*cos(theta)*Fy + sin(theta)*Fz)
  - m*R^2/2*(psi''*sin(theta) + psi'*theta'*cos(theta) + phi'') = -R*(cos(psi)*Fx + sin(psi)*Fy)
  - m*R^2/4*(psi''*cos(theta) - psi'*theta'*sin(theta)) + m*R^2/2*theta'*(psi'*sin(theta) + phi') - m*R^2/4*psi'*theta'*sin(theta) = 0
lint: {disable: [no-answers]}   # its accelerations have no short closed form to ask for

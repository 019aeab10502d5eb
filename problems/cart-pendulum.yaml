# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Rod pinned to a cart that rolls freely (an internal pin force)
# X: the cart's position; theta: the rod's angle from the downward vertical.
given: {M: kg, m: kg, L: m, g: m/s^2}
coordinates: {X: m, theta: rad}
points:
  P: [X, 0]
  C: [X + L/2*sin(theta), -L/2*cos(theta)]
bodies:
  cart: {mass: M, center: P}
  rod:  {mass: m, center: C, inertia: m*L^2/12, angle: theta}
forces:
  pin:   {between: [rod, cart], at: P, vector: [Px, Py]}
  track: {body: cart, vector: [0, Nc]}
gravity: [0, -g]
unknowns: [Px, Py, Nc]
moments: {rod: C}
equations:
  - M*X'' = -Px
  - Nc = M*g + Py
  - Px = m*(X'' + L/2*(cos(theta)*theta'' - sin(theta)*theta'^2))
  - Py - m*g = m*L/2*(sin(theta)*theta'' + cos(theta)*theta'^2)
  - -L/2*(sin(theta)*Py + cos(theta)*Px) = m*L^2/12*theta''
lint: {disable: [no-answers]}   # its accelerations have no short closed form to ask for

# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Double pendulum of two uniform rods (the pin between them declared once)
# theta1, theta2 from the downward vertical; the joint J is the end of rod 1.
given: {m: kg, L: m, g: m/s^2}
coordinates: {theta1: rad, theta2: rad}
points:
  O:  [0, 0]
  C1: [L/2*sin(theta1), -L/2*cos(theta1)]
  J:  [L*sin(theta1), -L*cos(theta1)]
  C2: [L*sin(theta1) + L/2*sin(theta2), -L*cos(theta1) - L/2*cos(theta2)]
bodies:
  rod1: {mass: m, center: C1, inertia: m*L^2/12, angle: theta1}
  rod2: {mass: m, center: C2, inertia: m*L^2/12, angle: theta2}
forces:
  hinge: {body: rod1, at: O, vector: [Ox, Oy]}
  joint: {between: [rod2, rod1], at: J, vector: [X, Y]}   # rod1 feels [-X, -Y]
gravity: [0, -g]
unknowns: [Ox, Oy, X, Y]
moments: {rod1: O, rod2: J}
equations:
  - Ox - X = m*L/2*(cos(theta1)*theta1'' - sin(theta1)*theta1'^2)
  - Oy - Y - m*g = m*L/2*(sin(theta1)*theta1'' + cos(theta1)*theta1'^2)
  - -L*(cos(theta1)*X + sin(theta1)*Y) - m*g*L/2*sin(theta1) = m*L^2/3*theta1''
  - X = m*(L*(cos(theta1)*theta1'' - sin(theta1)*theta1'^2) + L/2*(cos(theta2)*theta2'' - sin(theta2)*theta2'^2))
  - Y - m*g = m*(L*(sin(theta1)*theta1'' + cos(theta1)*theta1'^2) + L/2*(sin(theta2)*theta2'' + cos(theta2)*theta2'^2))
  # rod 2 about the joint J (which accelerates): sum M_J = I_C*alpha + m*r_JC x a_C
  - -m*g*L/2*sin(theta2) = m*L^2/3*theta2'' + m*L^2/2*(cos(theta2 - theta1)*theta1'' + sin(theta2 - theta1)*theta1'^2)
lint: {disable: [no-answers]}   # its accelerations have no short closed form to ask for

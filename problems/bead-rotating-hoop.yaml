# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Bead on a hoop spun at a constant rate about its vertical diameter (a moving frame)
# The hoop's frame H turns at Omega about the vertical z; theta is the bead's angle from the bottom.
given: {m: kg, R: m, g: m/s^2, Omega: rad/s}
coordinates: {theta: rad}
frames:
  H: {rotations: [[z, Omega*t]]}
points:
  P: {in: H, components: [R*sin(theta), 0, -R*cos(theta)]}
bodies:
  bead: {mass: m, center: P}
forces:
  # N1 towards the hoop's centre, N2 normal to the hoop's plane
  hoop: {body: bead, vector: {in: H, components: [-N1*sin(theta), N2, N1*cos(theta)]}}
gravity: [0, 0, -g]
unknowns: [N1, N2]
equations:
  # along the hoop, towards its centre, and normal to its plane (the five-term acceleration)
  - m*R*theta'' = m*Omega^2*R*sin(theta)*cos(theta) - m*g*sin(theta)
  - N1 - m*g*cos(theta) = m*(R*theta'^2 + Omega^2*R*sin(theta)^2)
  - N2 = 2*m*Omega*R*cos(theta)*theta'
lint: {disable: [no-answers]}   # its accelerations have no short closed form to ask for

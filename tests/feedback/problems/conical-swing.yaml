title: A swing seat on a chain, swinging and going round (a spherical pendulum)
# psi: the chain's angle from the downward vertical; chi: its azimuth about the vertical
dimension: 3
given: {M: kg, g: m/s^2, R: m}
coordinates: {psi: rad, chi: rad}
frames:
  turned: {rotations: [[z, chi]]}
  tilted: {parent: turned, rotations: [[y, psi]]}
points:
  hook: [0, 0, 0]
  seat: {from: hook, in: tilted, components: [0, 0, -R]}
bodies:
  rider: {mass: M, center: seat}
gravity: [0, 0, -g]
forces:
  chain: {body: rider, at: seat, vector: {in: tilted, components: [0, 0, S]}}
unknowns: [S]
equations:
  - S - M*g*cos(psi) = M*R*(psi'^2 + sin(psi)^2*chi'^2)
  - M*R*(psi'' - sin(psi)*cos(psi)*chi'^2) = -M*g*sin(psi)
  - M*R*(sin(psi)*chi'' + 2*cos(psi)*psi'*chi') = 0
answers:
  S: M*g*cos(psi) + M*R*(psi'^2 + sin(psi)^2*chi'^2)

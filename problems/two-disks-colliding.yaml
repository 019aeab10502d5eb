# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: Two smooth disks collide head on (momentum and the coefficient of restitution)
given: {m1: kg, m2: kg, v1: m/s, v2: m/s, e: 1, R: m}
points:
  C1: [0, 0]
  C2: [2*R, 0]
  P: [R, 0]        # the contact point; the normal is along x
bodies:
  disk1: {mass: m1, center: C1, draw: {shape: disk, size: R}}   # smooth: no spin, no tangential impulse
  disk2: {mass: m2, center: C2, draw: {shape: disk, size: R}}
impact:
  before: {disk1: {velocity: [v1, 0]}, disk2: {velocity: [v2, 0]}}
  after: {disk1: {velocity: [u1, 0]}, disk2: {velocity: [u2, 0]}}
  restitution:
    - {between: [disk2, disk1], at: P, normal: [1, 0], e: e}
forces:
  contact: {between: [disk2, disk1], at: P, vector: [J, 0]}   # on disk2; -J on disk1
unknowns: [u1, u2, J]
equations:
  - m1*u1 + m2*u2 = m1*v1 + m2*v2
  - u2 - u1 = e*(v1 - v2)
  - m2*(u2 - v2) = J
answers:
  u2: (m1*v1 + m2*v2 + m1*e*(v1 - v2))/(m1 + m2)
  J: m1*m2*(1 + e)*(v1 - v2)/(m1 + m2)

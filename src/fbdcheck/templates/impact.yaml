# yaml-language-server: $schema={schema}
title: A ballistic pendulum (a bullet embeds itself in a rod pinned at its top)
# impact: no coordinates — the configuration is the one at the instant of impact; the
# forces are impulses, each body's velocities are given before and stated after.
given: {mb: kg, M: kg, L: m, d: m, v0: m/s}
points:
  O: [0, 0]        # the pin
  C: [0, -L/2]     # the rod's centre
  B: [0, -d]       # where the bullet strikes
bodies:
  bullet: {mass: mb, center: B}
  rod: {mass: M, center: C, inertia: M*L^2/12}
impact:
  before: {bullet: {velocity: [v0, 0]}}   # the rod is at rest
  after:
    bullet: {velocity: [w*d, 0]}          # moves with the rod at B
    rod: {velocity: [w*L/2, 0], omega: w} # turns about O
forces:
  embed: {between: [bullet, rod], at: B, vector: [Px, Py]}
  pin: {body: rod, at: O, vector: [Ox, Oy]}
unknowns: [w, Px, Py, Ox, Oy]
moments: {rod: O}
equations:
  - mb*v0*d = (M*L^2/3 + mb*d^2)*w        # angular momentum about O, before = after
  - Px = mb*(w*d - v0)
  - Py = 0
  - Ox - Px = M*w*L/2
  - Oy = Py
answers:
  w: mb*v0*d/(M*L^2/3 + mb*d^2)

# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json
title: A ballistic pendulum (a bullet embeds itself in a rod pinned at its top)
# Angular momentum about the pin O is conserved through the impact (the pin's impulse has
# no moment about O; the bullet's on the rod and the rod's on the bullet cancel).
given: {mb: kg, M: kg, L: m, d: m, v0: m/s, g: m/s^2}
points:
  O: [0, 0]
  C: [0, -L/2]
  B: [0, -d]       # where the bullet strikes
gravity: [0, -g]   # the weights give no impulse over the instant: they are left out
bodies:
  bullet: {mass: mb, center: B}
  rod: {mass: M, center: C, inertia: M*L^2/12}
impact:
  before: {bullet: {velocity: [v0, 0]}}
  after:
    bullet: {velocity: [w*d, 0]}            # it moves with the rod at B
    rod: {velocity: [w*L/2, 0], omega: w}   # turning about O
forces:
  embed: {between: [bullet, rod], at: B, vector: [Px, Py]}
  pin: {body: rod, at: O, vector: [Ox, Oy]}
unknowns: [w, Px, Py, Ox, Oy]
moments: {rod: O}
equations:
  - mb*v0*d = (M*L^2/3 + mb*d^2)*w          # the system's angular momentum about O
  - Px = mb*(w*d - v0)                      # the bullet
  - Py = 0
  - Ox - Px = M*w*L/2                       # the rod
  - Oy = Py
answers:
  w: mb*v0*d/(M*L^2/3 + mb*d^2)

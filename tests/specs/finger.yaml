# A two-link finger (planar, revolute q1 and q2) with an elastic, tension-only flexor from a
# ground point over p0 (on the ground, at the q1 axis) and p1 (on the proximal link, at the
# q2 axis) to the distal link. At q = 0 the links stand upright and the cable runs straight
# up along x = r, touching both pulleys with wrap angle 0: the wrap angle on p0 is q1 and on
# p1 is q2 while both touch. For q1 < 0 or q2 < 0 the cable leaves that pulley (wrap:
# when_touching, the default). The finger hangs: gravity is along +y (the drawings turn it
# upside down), so q = 0 is its rest without the cable; the stretched flexor pulls it to q < 0.
model: finger
planar: true
gravity: [0, 9.81]
reference_q: [0.3, 0.3]
parameters:
  r: 0.008
  l1: 0.05
  l2: 0.04
  K: {value: 200, unit: N/m}
  l_v: {value: 0.118, unit: m}
bodies:
  - name: proximal
    parent: ground
    joint: {name: q1}
    mass: 0.02
    com: [0, 0.025]
    inertia: 4e-6
  - name: distal
    parent: proximal
    joint: {name: q2, at: [0, l1]}
    mass: 0.01
    com: [0, 0.02]
    inertia: 1.5e-6
pulleys:
  - {name: p0, body: ground, center: [0, 0], radius: r}
  - {name: p1, body: proximal, center: [0, l1], radius: r}
cables:
  - name: flexor
    path:
      - {attach: ground, at: [r, -0.03]}
      - {pulley: p0, side: right}
      - {pulley: p1, side: right}
      - {attach: distal, at: [r, l2]}
    model: {elastic: {stiffness: K, rest_length: l_v, tension_only: true}}

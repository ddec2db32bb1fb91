# The finger of finger.yaml with joint ranges [0, 1.6] rad on both joints (a finger does not
# bend backwards) and the flexor stiffness K a kernel input (for sweeps). Its free
# equilibrium bends q2 below 0, outside the range; with --respect-ranges both joints rest on
# their lower stops.
model: finger_ranges
planar: true
gravity: [0, 9.81]
reference_q: [0.3, 0.3]
parameters:
  r: 0.008
  l1: 0.05
  l2: 0.04
  K: {value: 200, unit: N/m, symbolic: true}
  l_v: {value: 0.118, unit: m}
bodies:
  - name: proximal
    parent: ground
    joint: {name: q1, range: [0, 1.6]}
    mass: 0.02
    com: [0, 0.025]
    inertia: 4e-6
  - name: distal
    parent: proximal
    joint: {name: q2, at: [0, l1], range: [0, 1.6]}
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

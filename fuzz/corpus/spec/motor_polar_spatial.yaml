# expect: 10:48 'polar' is only defined in planar models
# element: motor 'Mk'
model: m
planar: false
bodies:
  - {name: calf, parent: ground, joint: {name: q_a, axis: [0, 1, 0]}, mass: 1, inertia: [0.1, 0.1, 0.1]}
  - {name: thigh, parent: calf, joint: {name: q_k, at: [0, 0, 0.4], axis: [0, 1, 0]}, mass: 1, inertia: [0.1, 0.1, 0.1]}
motors:
  - name: Mk
    from: {body: calf, at: [0, 0, 0.4], polar: [0.1, 0]}
    to: {body: thigh, at: [0, 0, 0.1]}

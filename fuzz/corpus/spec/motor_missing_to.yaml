# expect: 8:5 missing 'to'
# element: motor 'Mk'
model: m
bodies:
  - {name: calf, parent: ground, joint: {name: q_a}, mass: 1, inertia: 0.1}
  - {name: thigh, parent: calf, joint: {name: q_k, at: [0, 0.4]}, mass: 1, inertia: 0.1}
motors:
  - name: Mk
    from: {body: calf, at: [0, 0.4]}

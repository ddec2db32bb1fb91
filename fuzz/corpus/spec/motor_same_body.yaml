# expect: 10:9 both ends of the motor are on body 'calf'
# element: motor 'Mk'
model: m
bodies:
  - {name: calf, parent: ground, joint: {name: q_a}, mass: 1, inertia: 0.1}
  - {name: thigh, parent: calf, joint: {name: q_k, at: [0, 0.4]}, mass: 1, inertia: 0.1}
motors:
  - name: Mk
    from: {body: calf, at: [0.1, 0.4]}
    to: {body: calf, at: [0, 0.1]}

# expect: 10:24 a contact point on the ground
# element: contact 'heel'
model: m
bodies:
  - name: shank
    parent: ground
    joint: {name: q1}
    points: {toe_pt: [0.1, -0.4]}
contacts:
  - {name: heel, body: ground, at: [0, 0]}

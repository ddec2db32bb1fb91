# expect: 11:24 body 'foot' not found
# element: contact 'heel'
# hint: known bodies: ground, shank
model: m
bodies:
  - name: shank
    parent: ground
    joint: {name: q1}
    points: {toe_pt: [0.1, -0.4]}
contacts:
  - {name: heel, body: foot, at: [0, -0.4]}

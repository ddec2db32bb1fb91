# expect: 11:24 point 'toe_tip' not found
# element: contact 'toe'
# hint: (known: toe_pt)
model: m
bodies:
  - name: shank
    parent: ground
    joint: {name: q1}
    points: {toe_pt: [0.1, -0.4]}
contacts:
  - {name: toe, point: toe_tip}

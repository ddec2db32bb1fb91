# expect: 11:12 duplicate contact name (first at line 10)
# element: contact 'toe'
model: m
bodies:
  - name: shank
    parent: ground
    joint: {name: q1}
    points: {toe_pt: [0.1, -0.4]}
contacts:
  - {name: toe, point: toe_pt}
  - {name: toe, body: shank, at: [0, -0.4]}

# expect: 11:24 same point as contact 'toe' (line 10)
# element: contact 'toe2'
model: m
bodies:
  - name: shank
    parent: ground
    joint: {name: q1}
    points: {toe_pt: [0.1, -0.4]}
contacts:
  - {name: toe, point: toe_pt}
  - {name: toe2, body: shank, at: [0.1, -0.4]}

# expect: 4:14 'reference_q' has 2 entries but the model has 1 coordinate
# element: 
model: m
reference_q: [0, 0]
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

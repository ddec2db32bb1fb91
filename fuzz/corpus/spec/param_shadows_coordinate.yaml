# expect: 5:3 shadows the joint coordinate 'q1'
# element: parameter 'q1'
model: m
parameters:
  q1: 0.1
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

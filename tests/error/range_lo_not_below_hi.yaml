# expect: 7:30 range of 'q1' is empty: lower bound 1.5 is not below upper bound 0.5
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1, range: [1.5, 0.5]}

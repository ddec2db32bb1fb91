# expect: 7:30 'names' is only for joints with several coordinates
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1, names: [q]}

# expect: 5:11 'ground' is reserved
# element: body 'ground'
model: m
bodies:
  - name: ground
    parent: ground
    joint: {name: q1}

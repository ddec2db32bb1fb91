# expect: 7:12 missing 'name'
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {type: revolute}

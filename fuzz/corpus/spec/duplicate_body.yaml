# expect: 8:11 duplicate body name
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
  - name: a
    parent: ground
    joint: {name: q2}

# expect: 7:29 unknown joint type 'hinge'
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1, type: hinge}

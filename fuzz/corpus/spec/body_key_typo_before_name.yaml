# expect: 6:5 unknown key 'nme' in a body
# element: body #1
# hint: did you mean 'name'?
model: m
bodies:
  - nme: a
    parent: ground
    joint: {name: q1}

# expect: 7:33 'actuated' must be true, false or a list of coordinates
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1, actuated: maybe}

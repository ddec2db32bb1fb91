# expect: 7:29 planar joint axis must be z or -z
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1, axis: x}

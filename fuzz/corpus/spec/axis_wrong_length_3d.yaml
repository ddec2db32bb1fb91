# expect: 9:29 'axis' must have 3 entries, found 2
# element: body 'a'
# hint: spatial
model: m
planar: false
bodies:
  - name: a
    parent: ground
    joint: {name: q1, axis: [0, 1]}

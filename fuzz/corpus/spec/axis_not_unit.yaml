# expect: 9:29 joint axis is not a unit vector at the defaults
# element: body 'a'
# hint: length 1.41421
model: m
planar: false
bodies:
  - name: a
    parent: ground
    joint: {name: q1, axis: [1, 1, 0]}

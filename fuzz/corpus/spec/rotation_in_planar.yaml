# expect: 8:33 'rotation' is only for spatial models
# element: body 'a'
# hint: 'offset'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1, rotation: [0, 0, 1]}

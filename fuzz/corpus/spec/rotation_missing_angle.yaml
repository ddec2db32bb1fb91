# expect: 8:33 missing 'angle'
# element: body 'a'
model: m
planar: false
bodies:
  - name: a
    parent: ground
    joint: {name: q1, rotation: {axis: [0, 1, 0]}}

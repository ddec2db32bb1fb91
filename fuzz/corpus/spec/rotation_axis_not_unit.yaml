# expect: 8:40 rotation axis is not a unit vector
# element: body 'a'
model: m
planar: false
bodies:
  - name: a
    parent: ground
    joint: {name: q1, rotation: {axis: [0, 2, 0], angle: 1}}

# expect: 8:46 joint axis is zero
# element: body 'a'
model: m
planar: false
bodies:
  - name: a
    parent: ground
    joint: {name: q1, type: prismatic, axis: [0, 0, 0]}

# expect: 4:9 'planar' must be true or false
# element: 
model: m
planar: maybe
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

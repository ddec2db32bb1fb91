# expect: 5:10 'support' is only defined for planar models
# element: 
model: m
planar: false
support: [0, 1]
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

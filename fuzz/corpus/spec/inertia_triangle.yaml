# expect: 9:14 violates the triangle inequality
# element: body 'a'
model: m
planar: false
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
    inertia: [1, 1, 3]

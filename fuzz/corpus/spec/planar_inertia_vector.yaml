# expect: 8:14 planar 'inertia' is the scalar izz, found a sequence
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
    inertia: [1, 2, 3]

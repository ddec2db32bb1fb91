# expect: 9:14 'inertia' is not positive semi-definite
# element: body 'a'
model: m
planar: false
bodies:
  - name: a
    parent: ground
    joint: {name: q1, axis: [0, 0, 1]}
    inertia: [[1, 2, 0], [2, 1, 0], [0, 0, 1]]

# expect: 8:11 'mass' must be a number or an expression, found a sequence
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
    mass: [1, 2]

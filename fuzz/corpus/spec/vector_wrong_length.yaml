# expect: 8:17 point 'p' must have 2 entries, found 3
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
    points: {p: [0, 0, 1]}

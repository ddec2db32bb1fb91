# expect: 8:11 'q1' is a joint coordinate
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
    com: [q1, 0]

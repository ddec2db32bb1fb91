# expect: 6:13 the body tree has a cycle: a -> a
# element: body 'a'
model: m
bodies:
  - name: a
    parent: a
    joint: {name: q1}

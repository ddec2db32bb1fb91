# expect: 9:13 the body tree has a cycle: b -> c -> b
# element: body 'b'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
  - name: b
    parent: c
    joint: {name: q2}
  - name: c
    parent: b
    joint: {name: q3}

# expect: 10:19 duplicate joint name 'q1'
# element: body 'b'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
  - name: b
    parent: a
    joint: {name: q1}

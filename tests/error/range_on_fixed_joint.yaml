# expect: 10:33 a fixed joint has no coordinate to give a range
# element: body 'b'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
  - name: b
    parent: a
    joint: {type: fixed, range: [0, 1]}

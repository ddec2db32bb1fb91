# expect: 11:33 a fixed joint has no coordinate to stop
# element: body 'b'
# hint: remove 'stops'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
  - name: b
    parent: a
    joint: {type: fixed, stops: plastic}

# expect: 7:36 a fixed joint has no coordinate to actuate
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {type: fixed, actuated: true}

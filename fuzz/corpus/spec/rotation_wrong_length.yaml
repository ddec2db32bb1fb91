# expect: 8:33 'rotation' must have 3 entries [yaw, pitch, roll], found 2
# element: body 'a'
model: m
planar: false
bodies:
  - name: a
    parent: ground
    joint: {name: q1, rotation: [0, pi/2]}

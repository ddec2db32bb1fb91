# expect: 10:81 'angle_offset' is only defined for planar loops
# element: loop 'l'
model: m
planar: false
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
loops:
  - {name: l, a: {body: a}, b: {body: ground}, orientation: true, angle_offset: 1}

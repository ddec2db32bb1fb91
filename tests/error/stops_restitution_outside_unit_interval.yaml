# expect: 8:60 restitution 1.5 is outside [0, 1]
# element: body 'a'
# hint: give e in [0, 1]
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1, range: [-1, 1], stops: {restitution: 1.5}}

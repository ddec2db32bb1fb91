# expect: 8:11 unknown name 'zz'
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
    mass: 2*zz

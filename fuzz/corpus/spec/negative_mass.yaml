# expect: 8:11 negative mass
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
    mass: -1

# expect: 9:5 duplicate key 'mass'
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
    mass: 1
    mass: 2

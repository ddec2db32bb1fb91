# expect: 7:55 'names' has 2 entries but a planar_floating joint has 3 coordinates (x, y, theta)
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: base, type: planar_floating, names: [x, y]}

# expect: 10:14 duplicate point name 'heel'
# element: body 'a'
model: m
ground:
  points: {heel: [0, 0]}
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
    points: {heel: [0, 1]}

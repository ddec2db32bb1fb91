# expect: 7:30 a range is two numbers, found a sequence
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1, range: [0, 1, 2]}

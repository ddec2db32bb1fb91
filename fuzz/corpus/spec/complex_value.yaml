# expect: 5:6 is not a finite real number
# element: parameter 'a'
model: m
parameters:
  a: sqrt(-1)
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

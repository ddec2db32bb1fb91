# expect: 6:6 is too large to evaluate: the number 1e400 is out of range
# element: parameter 'a'
# hint: below 1e308
model: m
parameters:
  a: 1e400
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

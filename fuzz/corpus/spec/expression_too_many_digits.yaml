# expect: 5:6 is too large to evaluate: a number in it has more than 10000 digits
# element: parameter 'a'
model: m
parameters:
  a: (10^1000)^20/(10^1000)^20
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

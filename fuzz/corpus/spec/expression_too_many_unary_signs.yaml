# expect: 6:6 is nested too deeply (80 unary signs, at most 64)
# element: parameter 'a'
# hint: write the value as a number
model: m
parameters:
  a: '--------------------------------------------------------------------------------1'
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

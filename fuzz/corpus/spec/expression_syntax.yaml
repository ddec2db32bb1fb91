# expect: 5:6 cannot parse expression '0.75*'
# element: parameter 'a'
model: m
parameters:
  a: 0.75*
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

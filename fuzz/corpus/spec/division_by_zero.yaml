# expect: 5:6 cannot evaluate expression '1/0'
# element: parameter 'a'
model: m
parameters:
  a: 1/0
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

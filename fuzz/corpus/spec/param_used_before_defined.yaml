# expect: 5:6 parameter 'b' is used before it is defined
# element: parameter 'a'
model: m
parameters:
  a: 2*b
  b: 1
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

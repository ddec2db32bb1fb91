# expect: 6:6 unknown name 'abc'
# element: parameter 'g'
# hint: known: pi
model: m
parameters:
  g: abc
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

# expect: 5:6 missing 'value'
# element: parameter 'K'
model: m
parameters:
  K: {symbolic: true}
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

# expect: 5:6 is too large to evaluate: an exponent of 65536 (at most 1024)
# element: parameter 'a'
model: m
parameters:
  a: 2^(2^(2^(2^2)))
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

# expect: 7:6 is too large to evaluate: an exponent of 3.8742e+08 (at most 1024)
# element: parameter 'b'
# hint: use smaller exponents
model: m
parameters:
  n: 9
  b: n^(9^9)
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

# expect: 5:6 is too large to evaluate: factorial of an argument beyond 1024
# element: parameter 'a'
model: m
parameters:
  a: factorial(200000)/factorial(199999)
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

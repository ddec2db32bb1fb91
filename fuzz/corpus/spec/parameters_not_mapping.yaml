# expect: 4:13 'parameters' must be a mapping
# element: 
model: m
parameters: [a, b]
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

# expect: 11:34 stiffness must be positive
# element: cable 'c'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
cables:
  - name: c
    path: [{attach: ground}, {attach: a}]
    model: {elastic: {stiffness: -5, rest_length: 0.1}}

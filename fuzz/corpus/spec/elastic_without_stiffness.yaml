# expect: 11:22 missing 'stiffness'
# element: cable 'c'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
cables:
  - name: c
    path: [{attach: ground}, {attach: a}]
    model: {elastic: {rest_length: 0.1}}

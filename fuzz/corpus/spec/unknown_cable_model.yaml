# expect: 11:12 unknown cable model 'stretchy'
# element: cable 'c'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
cables:
  - name: c
    path: [{attach: ground}, {attach: a}]
    model: stretchy

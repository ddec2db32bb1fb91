# expect: 10:11 a cable path needs at least two elements
# element: cable 'c'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
cables:
  - name: c
    path: [{attach: ground}]

# expect: 10:12 duplicate cable name
# element: cable 'c'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
cables:
  - {name: c, path: [{attach: ground}, {attach: a}]}
  - {name: c, path: [{attach: ground}, {attach: a}]}

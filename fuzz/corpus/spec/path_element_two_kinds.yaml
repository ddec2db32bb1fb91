# expect: 13:9 exactly one of 'attach', 'point' or 'pulley'
# element: cable 'c'
model: m
ground:
  points: {heel: [0, 0]}
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
cables:
  - name: c
    path:
      - {attach: ground, point: heel}
      - {attach: a}

# expect: 11:17 point 'heel' not found
# element: cable 'c'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
cables:
  - name: c
    path:
      - {point: heel}
      - {attach: a}

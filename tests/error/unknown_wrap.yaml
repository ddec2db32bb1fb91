# expect: 14:39 unknown wrap 'sometimes'
# element: cable 'c'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
pulleys:
  - {name: p, body: a, radius: 0.01}
cables:
  - name: c
    path:
      - {attach: ground}
      - {pulley: p, side: left, wrap: sometimes}
      - {attach: a}

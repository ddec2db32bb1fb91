# expect: 14:39 'wrap' belongs to pulley wraps only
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
      - {attach: a, at: [0, 1], wrap: always}
      - {pulley: p, side: left}
      - {attach: a}

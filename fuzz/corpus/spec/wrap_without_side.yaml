# expect: 14:9 wrap of pulley 'p' has no 'side'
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
      - {pulley: p}
      - {attach: a}

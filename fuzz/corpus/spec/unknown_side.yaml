# expect: 14:27 unknown side 'up'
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
      - {pulley: p, side: up}
      - {attach: a}

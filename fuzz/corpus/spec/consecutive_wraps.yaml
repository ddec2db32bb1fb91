# expect: 15:9 pulley 'p' is wrapped twice in a row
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
      - {pulley: p, side: left}
      - {pulley: p, side: left}
      - {attach: a}

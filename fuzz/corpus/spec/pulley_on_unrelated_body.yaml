# expect: 17:9 cable path through a pulley on an unrelated body
# element: cable 'c'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
  - name: b
    parent: ground
    joint: {name: q2}
pulleys:
  - {name: p, body: b, radius: 0.01}
cables:
  - name: c
    path:
      - {attach: ground}
      - {pulley: p, side: left}
      - {attach: a}

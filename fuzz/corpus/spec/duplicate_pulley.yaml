# expect: 10:12 duplicate pulley name
# element: pulley 'p'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
pulleys:
  - {name: p, body: a, radius: 0.01}
  - {name: p, body: a, radius: 0.02}

# expect: 9:32 radius must be positive
# element: pulley 'p'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
pulleys:
  - {name: p, body: a, radius: 0}

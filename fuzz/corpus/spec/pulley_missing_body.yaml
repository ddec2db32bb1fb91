# expect: 9:21 body 'shin' not found
# element: pulley 'p'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
pulleys:
  - {name: p, body: shin, radius: 0.01}

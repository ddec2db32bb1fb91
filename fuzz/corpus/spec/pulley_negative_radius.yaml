# expect: 10:32 radius must be positive
# element: pulley 'p'
# hint: use side: left/right to change the winding instead of a negative radius
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
pulleys:
  - {name: p, body: a, radius: -0.01}

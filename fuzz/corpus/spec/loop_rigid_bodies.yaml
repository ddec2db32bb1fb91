# expect: 13:46 loop between rigidly connected bodies 'a' and 'b'
# element: loop 'l'
# hint: only fixed joints
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
  - name: b
    parent: a
    joint: {type: fixed, at: [0.1, 0]}
loops:
  - {name: l, a: {body: a, at: [0.1, 0]}, b: {body: b}}

# expect: 7:47 unknown key 'restitutoin'
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1, range: [-1, 1], stops: {restitutoin: 0.5}}

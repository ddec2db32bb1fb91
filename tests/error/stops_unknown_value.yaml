# expect: 8:46 unknown stops value 'plastc'
# element: body 'a'
# hint: did you mean 'plastic'?
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1, range: [-1, 1], stops: plastc}

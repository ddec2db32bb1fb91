# expect: 9:5 unknown key 'mas' in a body
# element: body 'a'
# hint: did you mean 'mass'?
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
    mas: 1

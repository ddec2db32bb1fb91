# expect: 6:13 parent 'tibai' not found
# element: body 'a'
model: m
bodies:
  - name: a
    parent: tibai
    joint: {name: q1}

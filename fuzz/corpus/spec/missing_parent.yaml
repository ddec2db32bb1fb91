# expect: 5:5 missing 'parent'
# element: body 'a'
model: m
bodies:
  - name: a
    joint: {name: q1}

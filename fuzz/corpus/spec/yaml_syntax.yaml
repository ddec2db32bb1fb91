# expect: 5:12 YAML syntax error: illegal map value
# element: 
model: m
bodies:
  - name: a: b
    parent: ground
    joint: {name: q1}

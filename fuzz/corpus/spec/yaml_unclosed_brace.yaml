# expect: 8:9 YAML syntax error: end of map flow not found
# element: 
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1
  - name: b

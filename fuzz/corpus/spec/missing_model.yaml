# expect: 3:1 missing 'model'
# element: 
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

# expect: 3:8 model name 'quail-leg' is not a C identifier
# element: 
model: quail-leg
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

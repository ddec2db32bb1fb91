# expect: 5:3 'pi' is a reserved constant
# element: parameter 'pi'
model: m
parameters:
  pi: 3.14
bodies:
  - name: a
    parent: ground
    joint: {name: q1}

# expect: 10:51 a parameter is named 't'
# element: body 'a'
# hint: rename the parameter 't'
model: m
parameters:
  t: 0.3
bodies:
  - name: a
    parent: ground
    joint: {name: q1, actuated: true, prescribed: 2*t}
    mass: 1
    com: [0.1, 0]

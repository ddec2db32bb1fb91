# expect: 7:51 the program's rate is not a finite real number at t = 0
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1, actuated: true, prescribed: sqrt(t)}
    mass: 1
    com: [0.1, 0]

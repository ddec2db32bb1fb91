# expect: 9:51 unknown name 'omega'
# element: body 'a'
model: m
parameters:
  a_m: 0.3
bodies:
  - name: a
    parent: ground
    joint: {name: q1, actuated: true, prescribed: a_m*sin(omega*t)}
    mass: 1
    com: [0.1, 0]

# expect: 11:39 unknown key 'iyx' in 'inertia'
# element: body 'a'
# hint: did you mean
model: m
planar: false
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
    mass: 1
    inertia: {ixx: 1, iyy: 1, izz: 1, iyx: 0.1}

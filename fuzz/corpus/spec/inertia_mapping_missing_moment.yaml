# expect: 11:14 missing 'izz'
# element: body 'a'
# hint: ixx, iyy, izz
model: m
planar: false
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
    mass: 1
    inertia: {ixx: 1, iyy: 1, ixy: 0.1}

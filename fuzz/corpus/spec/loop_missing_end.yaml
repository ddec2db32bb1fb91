# expect: 17:5 missing 'b'
# element: loop 'knee'
# hint: add 'b:'
model: m
ground:
  points: {pivot: [0.1, 0]}
bodies:
  - name: crank
    parent: ground
    joint: {name: q1}
    points: {crank_tip: [0.05, 0]}
  - name: rocker
    parent: ground
    joint: {name: q2, at: [0.1, 0]}
    points: {rocker_tip: [0.1, 0], rocker_mid: [0.05, 0]}
loops:
  - {name: knee, a: {point: crank_tip}}

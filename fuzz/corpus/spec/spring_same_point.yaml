# expect: 11:40 both ends of the spring are the same point
# element: spring 's'
model: m
ground:
  points: {heel: [0, 0]}
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
springs:
  - {name: s, from: {point: heel}, to: {point: heel}, stiffness: 1}

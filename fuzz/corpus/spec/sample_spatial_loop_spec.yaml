model: arm_loop
planar: false
bodies:
  - name: upper
    parent: ground
    joint: {name: q1, axis: [0, 0, -1], rotation: [pi/2, 0, 0]}
  - name: lower
    parent: upper
    joint: {name: q2, type: prismatic, axis: [0.6, 0.8, 0], rotation: [0.3, -0.2, 0.1]}
  - name: tool
    parent: lower
    joint: {type: fixed, rotation: [0, pi/2, 0]}
loops:
  - {name: pin, a: {body: tool, at: [0, 0, 0.1]}, b: {body: ground, at: [1, 0, 0]},
     orientation: true}

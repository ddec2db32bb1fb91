model: sled
bodies:
  - name: base
    parent: ground
    joint: {name: base, type: planar_floating, names: [bx, by, bth], actuated: [x, bth]}
    mass: 1
    inertia: 0.01
  - name: arm
    parent: base
    joint: {name: q_arm, type: prismatic, axis: [0, 1], actuated: false}
  - name: mount
    parent: arm
    joint: {type: fixed, at: [0.1, 0]}
  - name: pole
    parent: ground
    joint: {name: body2, type: planar_floating}
loops:
  - {name: hold, a: {body: mount}, b: {body: pole, at: [0, 0.2]}, orientation: true,
     angle_offset: pi/4}
actuators: [body2_theta]

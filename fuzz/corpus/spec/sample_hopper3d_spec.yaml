model: hopper3d
planar: false                        # spatial: z up, gravity [0, 0, -9.81]
reference_q: [0, 0, 0.5, 0, 0, 0, 0]  # torso_x .. torso_roll, hip

parameters:
  m_torso: 5
  m_leg: 1
  l_leg: 0.4

bodies:
  - name: torso
    parent: ground
    joint: {name: torso, type: free}   # torso_x, torso_y, torso_z, torso_yaw, ..pitch, ..roll
    mass: m_torso
    inertia: {ixx: 0.1, iyy: 0.08, izz: 0.05, ixz: 0.01}
  - name: leg
    parent: torso
    joint:
      name: hip
      at: [0, 0, -0.1]
      axis: [0, 1, 0]                      # unit vector in the torso frame
      rotation: {axis: [1, 0, 0], angle: pi/12}
      actuated: true
    mass: m_leg
    com: [0, 0, -l_leg/2]
    inertia: [m_leg*l_leg^2/12, m_leg*l_leg^2/12, 0.001]
    points: {sole: [0, 0, -l_leg]}

contacts:
  - {name: foot, point: sole}

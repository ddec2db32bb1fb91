model: four_bar
planar: true
gravity: [0, -g]
reference_q: [pi/2, -1.145, 1.478]   # assembled: the loop closes here

parameters:
  g: 9.81
  l_crank: 0.05
  l_coupler: 0.12
  l_rocker: 0.10
  l_ground: 0.10
  m_link: 0.2
  h_foot: 0.03
  k_heel: {value: 500, symbolic: true, unit: N/m}

ground:
  points: {rocker_pivot: [l_ground, 0], anchor: [0.05, -0.05]}

bodies:
  - name: crank
    parent: ground
    joint: {name: q_crank, actuated: true}       # a motor at the crank
    mass: m_link/2
    com: [l_crank/2, 0]
    inertia: m_link/2*l_crank^2/12
  - name: coupler
    parent: crank
    joint: {name: q_coupler, at: [l_crank, 0]}
    mass: m_link
    com: [l_coupler/2, 0]
    inertia: m_link*l_coupler^2/12
    points: {coupler_tip: [l_coupler, 0], foot: [l_coupler/2, -h_foot]}
  - name: rocker
    parent: ground
    joint: {name: q_rocker, at: [l_ground, 0]}
    mass: m_link
    com: [l_rocker/2, 0]
    inertia: m_link*l_rocker^2/12
    points: {rocker_tip: [l_rocker, 0]}

loops:
  - name: knee                      # coupler_tip and rocker_tip coincide: 2 equations
    a: {point: coupler_tip}
    b: {point: rocker_tip}

contacts:
  - {name: toe, point: foot}
  - {name: heel, body: coupler, at: [0, -h_foot]}

actuators: [q_rocker]               # a second motor, at the rocker

springs:
  - {name: heel_spring, from: {point: anchor}, to: {body: coupler, at: [0, -h_foot]},
     stiffness: k_heel, rest_length: 0.05}

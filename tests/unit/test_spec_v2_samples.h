// Valid specs that use the elements of spec format v2 (closed loops, contacts, actuators,
// floating joints, spatial axes and rotations). The first two are the examples of
// docs/spec.md, verbatim; test_spec_v2.cpp checks what they resolve to.
#pragma once

// A planar four-bar linkage: crank and rocker hinge on the ground, the coupler hangs from
// the crank, and the loop 'knee' pins the coupler's tip to the rocker's tip. reference_q is
// the assembled configuration with the crank upright (elbow up).
inline const char* kFourBarSpec = R"(model: four_bar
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
)";

// A small spatial model: a torso floating freely (6 coordinates) and a leg on a hip whose
// axis is the torso's y axis, mounted with a fixed rotation of 15 degrees about x.
inline const char* kHopper3dSpec = R"(model: hopper3d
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
)";

// Planar floating base with named coordinates and a selection of actuated ones, plus a
// spatial orientation loop and Euler-angle rotations (not in the docs).
inline const char* kFloatingSpec = R"(model: sled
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
)";

inline const char* kSpatialLoopSpec = R"(model: arm_loop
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
)";

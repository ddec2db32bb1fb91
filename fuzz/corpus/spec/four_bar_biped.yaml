# The planar biped with crossed four-bar knees of Aoustin & Hamon, "Human like trajectory
# generation for a biped robot with a four-bar linkage for the knees" (Robotics and Autonomous
# Systems, 2013), ../shared/papers/four-bar-knee-biped.txt. Physical data: its Table 1 (taken
# from the Hydroid humanoid).
#
# Coordinates (13, as the paper's vector x): the hip position and trunk angle (a planar
# floating base at the hip), then per leg the hip, the knee linkage (three joints of the
# four-bar: bar AD on the femur at D, the tibia on bar AD at A, bar BC on the femur at C) and
# the ankle. Our angles are relative (the paper's are absolute); the dynamics are the same,
# in other coordinates. One loop per knee pins the end B of bar BC to the tibia: 2 equations
# per knee, the paper's eq (1).
#
# Four-bar geometry (Table 1): AB = l_a on the tibia, BC = l_b, CD = l_c on the femur,
# AD = l_d. "The tibia and the femur are at 90 degrees to the linkage" (paper, sec. 6): AB is
# perpendicular to the tibia axis, CD perpendicular to the femur axis. The bars BC and AD
# cross. What the paper leaves open, and what we chose:
#  - the tibia axis passes through the midpoint of AB; the femur axis is placed on the line
#    CD so that at full extension (AB parallel to CD) the femur and tibia axes are collinear:
#    C sits x_C = ((l_d^2 - l_b^2)/(l_a + l_c) - l_c)/2 from the tibia axis, and CD lies
#    h_k = sqrt(l_b^2 - (l_a/2 - x_C)^2) above AB. All joints at 0 is then the assembled,
#    straight, upright biped standing on both flat feet.
#  - the thigh length 0.392 runs from the hip to the line CD, the shin length from AB to the
#    ankle; s_1..s_5 are measured from the proximal joint (hip for the thigh, tibia plateau
#    for the shin, hip for the trunk): 0.169/0.392 = 0.431 is Winter's proximal ratio 0.433.
#  - the four-bar mass m_d = 1.2 kg (per knee) is split equally between the two bars, each a
#    uniform rod.
#  - the foot frame is at the ankle: the sole is H_p below it, the heel l_p behind, the toe
#    L_p - l_p ahead; the foot's centre of mass is s_px ahead of the ankle and s_py above the
#    sole (the reading consistent with the paper's eq (11)).
#  - actuators (the paper's six torques): ankles, hips and the knee motor driving bar AD
#    relative to the femur, the angle alpha_i (the paper's "actuated variable alpha_1").
model: four_bar_biped
planar: true
gravity: [0, -g]
# standing upright on both flat feet: hip height = thigh + h_k + shin + H_p
reference_q: [0, L_t + h_k + L_s + H_p, 0,  0, 0, 0, 0, 0,  0, 0, 0, 0, 0]

parameters:
  g: 9.81
  # Table 1
  m_f: {value: 0.678, unit: kg, doc: "foot mass"}
  L_p: {value: 0.207, unit: m, doc: "foot length"}
  l_p: {value: 0.072, unit: m, doc: "heel to ankle, horizontal"}
  H_p: {value: 0.064, unit: m, doc: "ankle height above the sole"}
  I_f: {value: 0.002, unit: kg m^2}
  s_px: {value: 0.0135, unit: m, doc: "foot CoM ahead of the ankle"}
  s_py: {value: 0.0321, unit: m, doc: "foot CoM above the sole"}
  m_s: {value: 2.188, unit: kg, doc: "shin mass"}
  L_s: {value: 0.392, unit: m, doc: "shin length"}
  I_s: {value: 0.028, unit: kg m^2}
  s_1: {value: 0.169, unit: m, doc: "shin CoM below the tibia plateau (s_1 = s_4)"}
  m_t: {value: 5.025, unit: kg, doc: "thigh mass"}
  L_t: {value: 0.392, unit: m, doc: "thigh length"}
  I_t: {value: 0.066, unit: kg m^2}
  s_2: {value: 0.169, unit: m, doc: "thigh CoM below the hip (s_2 = s_3)"}
  m_tr: {value: 29.27, unit: kg, doc: "trunk mass"}
  L_tr: {value: 0.403, unit: m, doc: "trunk length"}
  I_tr: {value: 0.815, unit: kg m^2}
  s_5: {value: 0.192, unit: m, doc: "trunk CoM above the hip"}
  m_d: {value: 1.2, unit: kg, doc: "four-bar knee mass (per knee)"}
  l_a: {value: 0.029, unit: m, doc: "AB, on the tibia"}
  l_b: {value: 0.035, unit: m, doc: "BC, crossed bar"}
  l_c: {value: 0.015, unit: m, doc: "CD, on the femur"}
  l_d: {value: 0.025, unit: m, doc: "AD, crossed bar"}
  # derived geometry of the linkage at full extension (see the header)
  x_C: {value: ((l_d^2 - l_b^2)/(l_a + l_c) - l_c)/2, unit: m, doc: "C relative to the femur axis"}
  h_k: {value: sqrt(l_b^2 - (l_a/2 - x_C)^2), unit: m, doc: "height of CD above AB, extended"}
  m_bar: m_d/2

ground: {}

bodies:
  - name: trunk
    parent: ground
    joint: {name: base, type: planar_floating, names: [x_h, y_h, q_trunk]}
    mass: m_tr
    com: [0, s_5]
    inertia: I_tr
    points: {head: [0, L_tr]}

  # ---- leg 1 ----
  - name: thigh_1
    parent: trunk
    joint: {name: hip_1, actuated: true}
    mass: m_t
    com: [0, -s_2]
    inertia: I_t
    points: {C_1: [x_C, -L_t], D_1: [x_C + l_c, -L_t]}
  - name: bar_ad_1
    parent: thigh_1
    joint: {name: alpha_1, at: [x_C + l_c, -L_t], actuated: true}
    mass: m_bar
    com: [(-l_a/2 - x_C - l_c)/2, -h_k/2]
    inertia: m_bar*l_d^2/12
  - name: shin_1
    parent: bar_ad_1
    joint: {name: tibia_1, at: [-l_a/2 - x_C - l_c, -h_k]}
    mass: m_s
    com: [l_a/2, -s_1]
    inertia: I_s
    points: {A_1: [0, 0], B_1: [l_a, 0], ankle_1: [l_a/2, -L_s]}
  - name: bar_bc_1
    parent: thigh_1
    joint: {name: bar_1, at: [x_C, -L_t]}
    mass: m_bar
    com: [(l_a/2 - x_C)/2, -h_k/2]
    inertia: m_bar*l_b^2/12
  - name: foot_1
    parent: shin_1
    joint: {name: ankle_1, at: [l_a/2, -L_s], actuated: true}
    mass: m_f
    com: [s_px, s_py - H_p]
    inertia: I_f
    points: {heel_1: [-l_p, -H_p], toe_1: [L_p - l_p, -H_p]}

  # ---- leg 2 ----
  - name: thigh_2
    parent: trunk
    joint: {name: hip_2, actuated: true}
    mass: m_t
    com: [0, -s_2]
    inertia: I_t
    points: {C_2: [x_C, -L_t], D_2: [x_C + l_c, -L_t]}
  - name: bar_ad_2
    parent: thigh_2
    joint: {name: alpha_2, at: [x_C + l_c, -L_t], actuated: true}
    mass: m_bar
    com: [(-l_a/2 - x_C - l_c)/2, -h_k/2]
    inertia: m_bar*l_d^2/12
  - name: shin_2
    parent: bar_ad_2
    joint: {name: tibia_2, at: [-l_a/2 - x_C - l_c, -h_k]}
    mass: m_s
    com: [l_a/2, -s_1]
    inertia: I_s
    points: {A_2: [0, 0], B_2: [l_a, 0], ankle_2: [l_a/2, -L_s]}
  - name: bar_bc_2
    parent: thigh_2
    joint: {name: bar_2, at: [x_C, -L_t]}
    mass: m_bar
    com: [(l_a/2 - x_C)/2, -h_k/2]
    inertia: m_bar*l_b^2/12
  - name: foot_2
    parent: shin_2
    joint: {name: ankle_2, at: [l_a/2, -L_s], actuated: true}
    mass: m_f
    com: [s_px, s_py - H_p]
    inertia: I_f
    points: {heel_2: [-l_p, -H_p], toe_2: [L_p - l_p, -H_p]}

loops:
  - name: knee_1            # B of bar BC on B of the tibia: the paper's eq (1)
    a: {body: bar_bc_1, at: [l_a/2 - x_C, -h_k]}
    b: {point: B_1}
  - name: knee_2
    a: {body: bar_bc_2, at: [l_a/2 - x_C, -h_k]}
    b: {point: B_2}

contacts:
  - {name: heel_1, point: heel_1}
  - {name: toe_1, point: toe_1}
  - {name: heel_2, point: heel_2}
  - {name: toe_2, point: toe_2}

# The biped of specs/four_bar_biped.yaml with revolute knees: the comparison model of
# Aoustin & Hamon (2013), ../shared/papers/four-bar-knee-biped.txt, same Table 1 data.
#
# 9 coordinates: the hip position and trunk angle (planar floating base at the hip), then
# per leg hip, knee and ankle (relative angles). A tree: no loops, so this is the model we
# check against MuJoCo and time side by side with it.
#
# What we chose (the paper does not say): the knee is a revolute joint at the end of the
# thigh (L_t below the hip); the shin runs L_s + h_k from the knee to the ankle, so the legs
# are as long as the four-bar legs at full extension; the four-bar mass m_d is lumped at
# the knee, in the thigh (its mass, centre of mass and inertia about it below). Centres of
# mass measured from the proximal joint, feet as in four_bar_biped.yaml.
model: revolute_knee_biped
planar: true
gravity: [0, -g]
reference_q: [0, L_t + h_k + L_s + H_p, 0,  0, 0, 0,  0, 0, 0]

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
  # the thigh with the knee mass m_d at its end
  m_tk: m_t + m_d
  s_tk: {value: (m_t*s_2 + m_d*L_t)/(m_t + m_d), unit: m, doc: "thigh+knee CoM below the hip"}
  I_tk: I_t + m_t*(s_2 - s_tk)^2 + m_d*(L_t - s_tk)^2
  L_sk: L_s + h_k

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
    mass: m_tk
    com: [0, -s_tk]
    inertia: I_tk
  - name: shin_1
    parent: thigh_1
    joint: {name: knee_1, at: [0, -L_t], actuated: true}
    mass: m_s
    com: [0, -s_1]
    inertia: I_s
  - name: foot_1
    parent: shin_1
    joint: {name: ankle_1, at: [0, -L_sk], actuated: true}
    mass: m_f
    com: [s_px, s_py - H_p]
    inertia: I_f
    points: {heel_1: [-l_p, -H_p], toe_1: [L_p - l_p, -H_p]}

  # ---- leg 2 ----
  - name: thigh_2
    parent: trunk
    joint: {name: hip_2, actuated: true}
    mass: m_tk
    com: [0, -s_tk]
    inertia: I_tk
  - name: shin_2
    parent: thigh_2
    joint: {name: knee_2, at: [0, -L_t], actuated: true}
    mass: m_s
    com: [0, -s_1]
    inertia: I_s
  - name: foot_2
    parent: shin_2
    joint: {name: ankle_2, at: [0, -L_sk], actuated: true}
    mass: m_f
    com: [s_px, s_py - H_p]
    inertia: I_f
    points: {heel_2: [-l_p, -H_p], toe_2: [L_p - l_p, -H_p]}

contacts:
  - {name: heel_1, point: heel_1}
  - {name: toe_1, point: toe_1}
  - {name: heel_2, point: heel_2}
  - {name: toe_2, point: toe_2}

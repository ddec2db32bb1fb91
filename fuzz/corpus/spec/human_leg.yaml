# The human-like biped of Chevallereau, Wenger, Aoustin et al., "Leg design for biped locomotion
# with mono-articular and bi-articular linear actuation" (Mechanism and Machine Theory, 2021)
# (../shared/papers/linear-motor-leg-design.txt): a 1.72 m, 62 kg human in the sagittal plane,
# data from its Table 1. The stance foot is flat on the ground and is the ground here (the
# paper's "support with one foot flat"); the stance leg rises from it, the trunk sits on the
# stance hip and the swing leg hangs from the trunk. The first three coordinates are the
# paper's q = [q_a, q_k, q_h] (relative angles, counter-clockwise, q_a from the
# perpendicular of the sole, its Fig. 2); the swing leg adds hip_2, knee_2, ankle_2.
#
# Table 1 gives masses, lengths and inertias but not the centres of mass; the paper says it
# uses Winter's parameters (its ref. [37]: D. A. Winter, Biomechanics and motor control of
# human movement, Wiley 2009, Table 4.1). We take from that table: thigh and leg (calf)
# centres of mass at 0.433 of the segment length from the proximal joint; foot centre of
# mass at 0.5 of its length; HAT (head, arms, trunk) centre of mass at 0.626 of the
# greater-trochanter-to-glenohumeral length 0.288 H above the hip (0.310 m; the trunk
# length 0.81 of Table 1 runs from the hip to the top of the head).
#
# The masses of Table 1 are Winter's mass fractions of 62 kg (0.678, 0.100, 0.0465, 0.0145)
# and its trunk, calf and foot inertias agree with Winter's radii of gyration (2.53, 0.048,
# 0.008 kg m^2). The thigh inertia of Table 1, 1.63 kg m^2, does not: Winter's radius of
# gyration 0.323 L gives 6.2 (0.323 * 0.424)^2 = 0.116 kg m^2, 14 times less, and 1.63 would
# put a 6.2 kg thigh's radius of gyration at 0.51 m, longer than the thigh. We use 0.116;
# I_thigh_paper keeps the printed value (docs/paper-errata.md).
#
# Also assumed: the foot's heel l_heel = 0.05 m behind the ankle; the foot height 0.07 m
# ("the height of the foot is 0.07 m") is the ankle's height above the sole.
model: human_leg
planar: true
gravity: [0, -g]
reference_q: [0, 0, 0, 0, 0, 0]   # upright, both legs straight

parameters:
  g: 9.81
  H: {value: 1.72, unit: m, doc: "body height"}
  M_body: {value: 62, unit: kg, doc: "body mass"}
  # Table 1
  m_trunk: {value: 42, unit: kg}
  L_trunk: {value: 0.81, unit: m}
  I_trunk: {value: 2.57, unit: kg m^2}
  m_thigh: {value: 6.2, unit: kg}
  L_thigh: {value: 0.424, unit: m}
  I_thigh_paper: {value: 1.63, unit: kg m^2, doc: "as printed in Table 1 (not used)"}
  I_thigh: {value: 6.2*(0.323*0.424)^2, unit: kg m^2, doc: "Winter's radius of gyration 0.323 L"}
  m_calf: {value: 2.88, unit: kg}
  L_calf: {value: 0.426, unit: m}
  I_calf: {value: 0.05, unit: kg m^2}
  m_foot: {value: 0.9, unit: kg}
  L_foot: {value: 0.20, unit: m}
  I_foot: {value: 0.009, unit: kg m^2}
  h_foot: {value: 0.07, unit: m, doc: "ankle height above the sole"}
  # Winter, Table 4.1: centre of mass / segment length from the proximal end
  c_thigh: {value: 0.433*L_thigh, unit: m, doc: "thigh CoM below the hip"}
  c_calf: {value: 0.433*L_calf, unit: m, doc: "calf CoM below the knee"}
  c_trunk: {value: 0.626*0.288*H, unit: m, doc: "HAT CoM above the hip"}
  l_heel: {value: 0.05, unit: m, doc: "heel behind the ankle (assumed)"}
  c_foot: {value: 0.5*L_foot - l_heel, unit: m, doc: "foot CoM ahead of the ankle"}

ground:
  points: {ankle_1: [0, h_foot], heel_1: [-l_heel, 0], toe_1: [L_foot - l_heel, 0]}

bodies:
  # ---- stance leg, from the foot up ----
  - name: calf_1
    parent: ground
    joint: {name: q_a, at: [0, h_foot], actuated: true}
    mass: m_calf
    com: [0, L_calf - c_calf]
    inertia: I_calf
    points: {knee_1: [0, L_calf]}
  - name: thigh_1
    parent: calf_1
    joint: {name: q_k, at: [0, L_calf], actuated: true}
    mass: m_thigh
    com: [0, L_thigh - c_thigh]
    inertia: I_thigh
    points: {hip_1: [0, L_thigh]}
  - name: trunk
    parent: thigh_1
    joint: {name: q_h, at: [0, L_thigh], actuated: true}
    mass: m_trunk
    com: [0, c_trunk]
    inertia: I_trunk
    points: {head: [0, L_trunk]}
  # ---- swing leg, from the hip down ----
  - name: thigh_2
    parent: trunk
    joint: {name: hip_2, actuated: true}
    mass: m_thigh
    com: [0, -c_thigh]
    inertia: I_thigh
    points: {knee_2: [0, -L_thigh]}
  - name: calf_2
    parent: thigh_2
    joint: {name: knee_2, at: [0, -L_thigh], actuated: true}
    mass: m_calf
    com: [0, -c_calf]
    inertia: I_calf
    points: {ankle_2: [0, -L_calf]}
  - name: foot_2
    parent: calf_2
    joint: {name: ankle_2, at: [0, -L_calf], actuated: true}
    mass: m_foot
    com: [c_foot, -h_foot/2]
    inertia: I_foot
    points: {heel_2: [-l_heel, -h_foot], toe_2: [L_foot - l_heel, -h_foot]}

contacts:
  - {name: heel_2, point: heel_2}
  - {name: toe_2, point: toe_2}

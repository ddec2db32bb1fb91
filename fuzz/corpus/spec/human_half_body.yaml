# One leg of the human of specs/human_leg.yaml (Chevallereau, Wenger, Aoustin et al. 2021,
# Table 1; centres of mass from Winter, as there) carrying half of the HAT (head, arms,
# trunk): the model of the paper's squat (its section 3.1), in which both legs move alike
# and each foot carries half of the load. By the symmetry, the ankle, knee and hip torques
# of each leg are those of this single leg with half of the trunk's mass and inertia
# (examples/linear_motor/motions.cpp, docs/linear_motor_motions.md).
#
# The foot is flat on the ground and is the ground here. Coordinates: the paper's
# q = [q_a, q_k, q_h], relative angles counter-clockwise, q_a the calf from the
# perpendicular of the sole (its Fig. 2), as the stance leg of specs/human_leg.yaml.
# The thigh inertia is Winter's, not Table 1's 1.63 kg m^2 (docs/paper-errata.md).
model: human_half_body
planar: true
gravity: [0, -g]
reference_q: [0, 0, 0]   # upright

parameters:
  g: 9.81
  H: {value: 1.72, unit: m, doc: "body height"}
  # Table 1 (the trunk halved)
  m_trunk: {value: 42, unit: kg, doc: "the whole HAT"}
  I_trunk: {value: 2.57, unit: kg m^2, doc: "the whole HAT"}
  m_half_trunk: {value: m_trunk/2, unit: kg}
  I_half_trunk: {value: I_trunk/2, unit: kg m^2}
  L_trunk: {value: 0.81, unit: m}
  m_thigh: {value: 6.2, unit: kg}
  L_thigh: {value: 0.424, unit: m}
  I_thigh: {value: 6.2*(0.323*0.424)^2, unit: kg m^2, doc: "Winter: radius of gyration 0.323 L"}
  m_calf: {value: 2.88, unit: kg}
  L_calf: {value: 0.426, unit: m}
  I_calf: {value: 0.05, unit: kg m^2}
  # the foot is the ground; its mass and centre of mass enter only the ZMP of
  # examples/linear_motor/motions.cpp (a foot at rest on the ground)
  m_foot: {value: 0.9, unit: kg}
  L_foot: {value: 0.20, unit: m}
  h_foot: {value: 0.07, unit: m, doc: "ankle height above the sole"}
  # Winter, Table 4.1, as in specs/human_leg.yaml
  c_thigh: {value: 0.433*L_thigh, unit: m, doc: "thigh CoM below the hip"}
  c_calf: {value: 0.433*L_calf, unit: m, doc: "calf CoM below the knee"}
  c_trunk: {value: 0.626*0.288*H, unit: m, doc: "HAT CoM above the hip"}
  l_heel: {value: 0.05, unit: m, doc: "heel behind the ankle (assumed)"}
  c_foot: {value: 0.5*L_foot - l_heel, unit: m, doc: "foot CoM ahead of the ankle"}

ground:
  points: {ankle: [0, h_foot], heel: [-l_heel, 0], toe: [L_foot - l_heel, 0]}

bodies:
  - name: calf
    parent: ground
    joint: {name: q_a, at: [0, h_foot], actuated: true}
    mass: m_calf
    com: [0, L_calf - c_calf]
    inertia: I_calf
    points: {knee: [0, L_calf]}
  - name: thigh
    parent: calf
    joint: {name: q_k, at: [0, L_calf], actuated: true}
    mass: m_thigh
    com: [0, L_thigh - c_thigh]
    inertia: I_thigh
    points: {hip: [0, L_thigh]}
  - name: half_trunk
    parent: thigh
    joint: {name: q_h, at: [0, L_thigh], actuated: true}
    mass: m_half_trunk
    com: [0, c_trunk]
    inertia: I_half_trunk
    points: {head: [0, L_trunk]}

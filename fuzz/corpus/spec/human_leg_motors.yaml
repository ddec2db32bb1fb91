# The stance leg of specs/human_leg.yaml (Chevallereau, Wenger, Aoustin et al. 2021, Table 1)
# with the five linear motors of the paper's Fig. 1 placed by design parameters, all
# symbolic: the kernels take them as inputs and give the lengths, lever arms and their
# parameter derivatives an attachment optimiser needs (sinew reproduce linear-motor).
#
# Coordinates: the paper's q = [q_a, q_k, q_h], relative angles counter-clockwise (q_a the
# calf from the perpendicular of the sole; the stance foot is the ground).
#
# Mono-articular motors M_a, M_k, M_h (the paper's section 4): the distal attachment A at
# distance dA_j from the joint centre O_j on the distal body, the proximal B on the proximal
# body's axis at dB_j; qAB_j is the angle A O_j B at q_j = 0, so that
#   L^2 = dA^2 + dB^2 - 2 dA dB cos(qAB + q_j),  dL/dq_j = dA dB sin(qAB + q_j) / L  (eqs 16-17).
# Bi-articular M_ak (ankle-knee) and M_kh (knee-hip) (section 5, appendix 8.2): A at dA, angle
# qA from the downward vertical of the distal body of the first joint, (sin qA, -cos qA); B at
# dB, angle qB from the axis of the proximal body of the second joint, (-sin qB, cos qB),
# so that the lever arms are the paper's eqs 22-23 (l: calf or thigh length).
# Attachment regions (section 6): A within 0.1 m of its joint; B of a mono-articular motor on
# the axis 0..0.4 m from the joint; B of a bi-articular motor within 0.1 m of its joint.
model: human_leg_motors
planar: true
gravity: [0, -g]

parameters:
  g: 9.81
  L_calf: {value: 0.426, unit: m}
  L_thigh: {value: 0.424, unit: m}
  L_trunk: {value: 0.81, unit: m}
  h_foot: {value: 0.07, unit: m, doc: "ankle height above the sole"}
  # design variables (defaults: the paper's heuristic-style starting values)
  dA_a:  {value: 0.1, symbolic: true, unit: m}
  qAB_a: {value: 1.2, symbolic: true, unit: rad}
  dB_a:  {value: 0.17, symbolic: true, unit: m}
  dA_k:  {value: 0.1, symbolic: true, unit: m}
  qAB_k: {value: -1.5, symbolic: true, unit: rad}
  dB_k:  {value: 0.11, symbolic: true, unit: m}
  dA_h:  {value: 0.1, symbolic: true, unit: m}
  qAB_h: {value: -0.45, symbolic: true, unit: rad}
  dB_h:  {value: 0.14, symbolic: true, unit: m}
  dA_ak: {value: 0.1, symbolic: true, unit: m}
  qA_ak: {value: 1.4, symbolic: true, unit: rad}
  dB_ak: {value: 0.1, symbolic: true, unit: m}
  qB_ak: {value: -2.2, symbolic: true, unit: rad}
  dA_kh: {value: 0.1, symbolic: true, unit: m}
  qA_kh: {value: -1.0, symbolic: true, unit: rad}
  dB_kh: {value: 0.1, symbolic: true, unit: m}
  qB_kh: {value: -0.7, symbolic: true, unit: rad}

bodies:
  - name: calf
    parent: ground
    joint: {name: q_a, at: [0, h_foot]}
    mass: 2.88
    com: [0, 0.567*L_calf]
    inertia: 0.05
  - name: thigh
    parent: calf
    joint: {name: q_k, at: [0, L_calf]}
    mass: 6.2
    com: [0, 0.567*L_thigh]
    inertia: 6.2*(0.323*0.424)^2
  - name: trunk
    parent: thigh
    joint: {name: q_h, at: [0, L_thigh]}
    mass: 42
    com: [0, 0.626*0.288*1.72]
    inertia: 2.57
    points: {head: [0, L_trunk]}

motors:
  - name: Ma
    from: {body: ground, at: [0, h_foot], polar: [dA_a, pi/2 - qAB_a]}
    to: {body: calf, polar: [dB_a, pi/2]}
  - name: Mak
    from: {body: ground, at: [0, h_foot], polar: [dA_ak, qA_ak - pi/2]}
    to: {body: thigh, polar: [dB_ak, qB_ak + pi/2]}
  - name: Mk
    from: {body: calf, at: [0, L_calf], polar: [dA_k, pi/2 - qAB_k]}
    to: {body: thigh, polar: [dB_k, pi/2]}
  - name: Mkh
    from: {body: calf, at: [0, L_calf], polar: [dA_kh, qA_kh - pi/2]}
    to: {body: trunk, polar: [dB_kh, qB_kh + pi/2]}
  - name: Mh
    from: {body: thigh, at: [0, L_thigh], polar: [dA_h, pi/2 - qAB_h]}
    to: {body: trunk, polar: [dB_h, pi/2]}

# Quail leg with the long ligament made elastic and two single-joint ligaments added at the
# toe (finger) and ankle joints (Chevallereau & Abourachid 2021, section 3). Geometry,
# coordinates and units as in quail_leg.yaml (m g = 1 N, so forces read as F/mg).
# The added ligaments wrap their own pulleys, concentric with the joints, on the left
# side (the paper's s_d = s_c = -1, "the left side must be used"): their lengths are
# l_d0 - R_d q1 and l_c0 - R_c q2 exactly. Attachment points are not given in the paper; any
# points that keep the ligament wrapped give the same moment arm.
model: quail_leg_3cables
planar: true
gravity: [0, -g]
reference_q: [0.0493, -0.5055, 1.2325, -1.8279]
support: [l_x1, l_x2]

parameters:
  l_p: {value: 0.0329, unit: m, doc: "tarsometatarsus (foot) length"}
  l_j: {value: 0.0511, unit: m, doc: "tibiotarsus (leg) length"}
  l_c: {value: 0.04, unit: m, doc: "femur (thigh) length"}
  r_d: {value: 0.002, unit: m, symbolic: true, doc: "finger (toe) pulley radius"}
  r_c: {value: 0.0047, unit: m, doc: "ankle pulley radius"}
  r_g: {value: 0.0074, unit: m, doc: "knee pulley radius"}
  L_CoM: {value: 0.0505, unit: m, doc: "CoM from the ligament attachment, body x"}
  l_CoM: {value: 0.0168, unit: m, doc: "CoM from the ligament attachment, body y"}
  L_at: {value: 0.0027, unit: m, doc: "hip from the ligament attachment (S32), body x"}
  l_at: {value: 0.0215, unit: m, doc: "hip from the ligament attachment (S32), body y"}
  l_x1: {value: -0.02, unit: m, doc: "rear end of the toes"}
  l_x2: {value: 0.04, unit: m, doc: "front end of the toes"}
  g: {value: 9.81, unit: m/s^2}
  m: {value: 1/g, unit: kg, doc: "so that m g = 1 N"}

  K: {value: 20000, unit: N/m, symbolic: true, doc: "long cable stiffness"}
  l_v: {value: 0.169, unit: m, symbolic: true, doc: "long cable rest length"}
  K_d: {value: 20000, unit: N/m, symbolic: true, doc: "finger ligament stiffness"}
  K_c: {value: 20000, unit: N/m, symbolic: true, doc: "ankle ligament stiffness"}
  R_d: {value: 0.0032, unit: m, symbolic: true, doc: "finger ligament pulley radius"}
  R_c: {value: 0.0022, unit: m, symbolic: true, doc: "ankle ligament pulley radius"}
  l_vd: {value: 0.02, unit: m, symbolic: true, doc: "finger ligament rest length"}
  l_vc: {value: 0.02, unit: m, symbolic: true, doc: "ankle ligament rest length"}

ground:
  points:
    toe_rear: [l_x1, 0]
    toe_front: [l_x2, 0]
    finger_lig_anchor: [0.012, 0]

bodies:
  - name: tarsus
    parent: ground
    joint: {name: q1, type: revolute, at: [0, r_d]}
    points: {ankle: [0, l_p], finger_lig_insert: [0.003, 0.012], ankle_lig_anchor: [0.003, l_p - 0.012]}
  - name: tibia
    parent: tarsus
    joint: {name: q2, type: revolute, at: [0, l_p]}
    points: {knee: [0, l_j], ankle_lig_insert: [0.003, 0.012]}
  - name: femur
    parent: tibia
    joint: {name: q3, type: revolute, at: [0, l_j]}
    points: {hip: [0, l_c]}
  - name: trunk
    parent: femur
    joint: {name: q4, type: revolute, at: [0, l_c]}
    mass: m
    com: [L_CoM - L_at, l_CoM - l_at]
    points: {attach_S32: [-L_at, -l_at]}

pulleys:
  - {name: toe_pulley, body: ground, center: [0, r_d], radius: r_d}
  - {name: ankle_pulley, body: tarsus, center: [0, l_p], radius: r_c}
  - {name: knee_pulley, body: tibia, center: [0, l_j], radius: r_g}
  - {name: finger_lig_pulley, body: ground, center: [0, r_d], radius: R_d}
  - {name: ankle_lig_pulley, body: tarsus, center: [0, l_p], radius: R_c}

cables:
  - name: long
    path:
      - {point: toe_rear}                       # runs along the toes, under the toe pulley
      - {pulley: toe_pulley, side: right, wrap: always}
      - {pulley: ankle_pulley, side: left, wrap: always}
      - {pulley: knee_pulley, side: right, wrap: always}
      - {point: attach_S32}
    model: {elastic: {stiffness: K, rest_length: l_v, tension_only: true}}
  - name: finger
    path:
      - {point: finger_lig_anchor}
      - {pulley: finger_lig_pulley, side: left, wrap: always}   # the paper's s_d = -1
      - {point: finger_lig_insert}
    model: {elastic: {stiffness: K_d, rest_length: l_vd, tension_only: true}}
  - name: ankle
    path:
      - {point: ankle_lig_anchor}
      - {pulley: ankle_lig_pulley, side: left, wrap: always}    # the paper's s_c = -1
      - {point: ankle_lig_insert}
    model: {elastic: {stiffness: K_c, rest_length: l_vc, tension_only: true}}

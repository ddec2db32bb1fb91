# Quail leg with the four bio-inspired ligaments of Chevallereau & Abourachid 2021, section 4
# (their Fig. 17): finger-ankle (da), ankle-knee (ak), and two knee-hip ligaments passing on
# either side of the knee pulley (kh, kh2), all elastic. Geometry, coordinates and units as
# in quail_leg.yaml (m g = 1 N). The ankle-knee ligament runs on a smaller knee pulley,
# r_g2 = 3/4 r_c. Anchor points on the bones are not given in the paper; they only fix the
# constant part of each length. Note that kh2 leaves the knee pulley on the other side, so
# its hip term is not the l_4(q4) of kh (the paper uses l_4 for both: docs/paper-errata.md).
model: quail_leg_bio4
planar: true
gravity: [0, -g]
reference_q: [0.1403, -0.2752, 0.5491, -1.6221]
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

  r_g2: {value: 0.75*r_c, unit: m, doc: "knee pulley of the ankle-knee ligament (3/4 r_c)"}
  K_da: {value: 60000, unit: N/m, symbolic: true}
  K_ak: {value: 60000, unit: N/m, symbolic: true}
  K_kh: {value: 60000, unit: N/m, symbolic: true}
  K_kh2: {value: 60000, unit: N/m, symbolic: true}
  l_vda: {value: 0.05, unit: m, symbolic: true}
  l_vak: {value: 0.05, unit: m, symbolic: true}
  l_vkh: {value: 0.05, unit: m, symbolic: true}
  l_vkh2: {value: 0.05, unit: m, symbolic: true}

ground:
  points:
    toe_rear: [l_x1, 0]
    toe_front: [l_x2, 0]

bodies:
  - name: tarsus
    parent: ground
    joint: {name: q1, type: revolute, at: [0, r_d]}
    points: {ankle: [0, l_p], ak_anchor: [0.003, l_p - 0.012]}
  - name: tibia
    parent: tarsus
    joint: {name: q2, type: revolute, at: [0, l_p]}
    points: {knee: [0, l_j], da_insert: [0.003, 0.012], kh_anchor: [0.004, l_j - 0.012], kh2_anchor: [0.010, l_j - 0.015]}
  - name: femur
    parent: tibia
    joint: {name: q3, type: revolute, at: [0, l_j]}
    points: {hip: [0, l_c], ak_insert: [0.008, 0.012]}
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
  - {name: knee_pulley_ak, body: tibia, center: [0, l_j], radius: r_g2}

cables:
  - name: da          # finger-ankle (yellow): l_da0 + r_d q1 - r_c q2  (eq 46)
    path:
      - {point: toe_rear}
      - {pulley: toe_pulley, side: right, wrap: always}
      - {pulley: ankle_pulley, side: left, wrap: always}
      - {point: da_insert}
    model: {elastic: {stiffness: K_da, rest_length: l_vda, tension_only: true}}
  - name: ak          # ankle-knee (green): l_ak0 - r_c q2 - r_g2 q3  (eq 47)
    path:
      - {point: ak_anchor}
      - {pulley: ankle_pulley, side: left, wrap: always}
      - {pulley: knee_pulley_ak, side: left, wrap: always}
      - {point: ak_insert}
    model: {elastic: {stiffness: K_ak, rest_length: l_vak, tension_only: true}}
  - name: kh          # knee-hip (blue), right of the knee: l_kh0 + r_g q3 + l_4(q4)  (eq 48)
    path:
      - {point: kh_anchor}
      - {pulley: knee_pulley, side: right, wrap: always}
      - {point: attach_S32}
    model: {elastic: {stiffness: K_kh, rest_length: l_vkh, tension_only: true}}
  - name: kh2         # knee-hip (blue), left of the knee: l_kh20 - r_g q3 + ...(q4)  (eq 49)
    path:
      - {point: kh2_anchor}
      - {pulley: knee_pulley, side: left, wrap: always}
      - {point: attach_S32}
    model: {elastic: {stiffness: K_kh2, rest_length: l_vkh2, tension_only: true}}

# Quail leg held by one long ligament attached at point S031 instead of S032 (Chevallereau &
# Abourachid, "Modeling of bird leg", 2021, section 2.4.1, Figs 8-9). Everything else is
# specs/quail_leg.yaml (see its header for the coordinates and units).
#
# The paper gives no coordinates for S031; it says only that S031 is closer to the hip than
# S032 and that the same type of equilibrium results. We take S031 halfway between the hip and
# S032 on the line joining them, (-L_at/2, -l_at/2) from the hip in the trunk frame: only the
# attachment's distance to the hip changes (10.8 mm instead of 21.7 mm), not its direction, so
# the comparison isolates the effect the paper describes. Results with this point are a
# qualitative reproduction of Figs 8-9, not a quantitative one.
model: quail_leg_s031
planar: true
gravity: [0, -g]
reference_q: [0.0493, -0.5055, 1.1088, -1.4057]   # measured configuration (paper, sec 2.4)
support: [l_x1, l_x2]                             # the toes on the ground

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

ground:
  points:
    toe_rear: [l_x1, 0]
    toe_front: [l_x2, 0]

bodies:
  - name: tarsus
    parent: ground
    joint: {name: q1, type: revolute, at: [0, r_d]}
    points: {ankle: [0, l_p]}
  - name: tibia
    parent: tarsus
    joint: {name: q2, type: revolute, at: [0, l_p]}
    points: {knee: [0, l_j]}
  - name: femur
    parent: tibia
    joint: {name: q3, type: revolute, at: [0, l_j]}
    points: {hip: [0, l_c]}
  - name: trunk
    parent: femur
    joint: {name: q4, type: revolute, at: [0, l_c]}
    mass: m
    com: [L_CoM - L_at, l_CoM - l_at]
    points: {attach_S31: [-L_at/2, -l_at/2]}   # see the header

pulleys:
  - {name: toe_pulley, body: ground, center: [0, r_d], radius: r_d}
  - {name: ankle_pulley, body: tarsus, center: [0, l_p], radius: r_c}
  - {name: knee_pulley, body: tibia, center: [0, l_j], radius: r_g}

cables:
  - name: long
    path:
      - {point: toe_rear}                       # runs along the toes, under the toe pulley
      - {pulley: toe_pulley, side: right, wrap: always}
      - {pulley: ankle_pulley, side: left, wrap: always}
      - {pulley: knee_pulley, side: right, wrap: always}
      - {point: attach_S31}
    model: inextensible

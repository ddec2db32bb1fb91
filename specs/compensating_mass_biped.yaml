# The simplified biped with a compensating mass (Vukobratovic & Frank, "On the stability of
# biped locomotion", Appendix I), one half-step: both feet stay on the ground, the legs
# follow the program alpha(t) = (alpha_m/2)(1 - cos(2 pi t/T)) (the angle between the legs,
# 0 -> alpha_m -> 0 over the half-step period T), the trunk stays upright, and a
# compensating mass m_c on a lever of length c moves in two angles: psi (about the lateral
# y axis, in the sagittal plane) and theta (about the lever's longitudinal x axis, in the
# frontal plane).
#
# Geometry and masses are ours (the paper gives none): a human-sized machine of about
# 57 kg, ratios a/c = leg length / lever = 1.33, m_c / total = 0.35.
#
# How the balance is modelled. The foot in support is a point (a rubber tip): the ground
# can push and hold by friction but apply no moment. The machine's pose is a program, so
# its two tipping angles about the support point (roll about x, pitch about y) are
# prescribed but NOT actuated: nothing holds them but the motion of the compensating mass.
# Their two rows of the equations of motion are the paper's moment conditions M_x = 0,
# M_y = 0 (AI.1-AI.2), which Sinew emits as reduced_mass_matrix / reduced_bias for the
# free, actuated lever angles psi and theta. The sliding foot touches the ground without
# load. The support moves to the front foot at T/2, when the legs are at rest (alpha = 
# alpha_m): the half-step is two parts, selected by the kernel inputs sag and lat:
#   part 1 (0 < t < T/2): sag = +1, lat = +1: the rear (left) foot supports, the hip is
#     ahead of it, the right foot slides forward;
#   part 2 (T/2 < t < T): sag = -1, lat = -1: the front (right) foot supports, the left
#     slides up beside it.
# The next half-step is the mirror image (y -> -y), hence the repeatability conditions
# psi_0 = psi_T, theta_0 = -theta_T (and the same for the rates).
model: compensating_mass_biped
planar: false
gravity: [0, 0, -g]

parameters:
  g: 9.81
  T: {value: 1.2, symbolic: true, unit: s, doc: "half-step period"}
  alpha_m: {value: 0.6, symbolic: true, unit: rad, doc: "largest angle between the legs"}
  sag: {value: 1, symbolic: true, doc: "+1: support behind the hip (part 1), -1: ahead (part 2)"}
  lat: {value: 1, symbolic: true, doc: "+1: support on the left hip (part 1), -1: right (part 2)"}
  l: {value: 0.8, unit: m, doc: "leg length, foot tip to hip (the paper's a)"}
  w: {value: 0.12, unit: m, doc: "hip width, distance between the hip joints (2b)"}
  h_b: {value: 0.15, unit: m, doc: "trunk centre of mass above the hip line"}
  e: {value: 0.3, unit: m, doc: "lever pivot above the hip line (d)"}
  c: {value: 0.6, unit: m, doc: "lever length, pivot to the compensating mass"}
  m_leg: {value: 6, unit: kg, doc: "each leg (m_a), a uniform rod"}
  m_b: {value: 25, unit: kg, doc: "trunk (m_b)"}
  m_c: {value: 20, unit: kg, doc: "compensating mass, a point on a massless lever"}

bodies:
  - name: tip_roll               # the support point: tipping about the ground x axis
    parent: ground
    joint: {name: roll, axis: [1, 0, 0], prescribed: 0}
  - name: stance_leg             # tipping about y = the stance leg's angle from vertical
    parent: tip_roll
    joint: {name: pitch, axis: [0, 1, 0], prescribed: sag*alpha_m/4*(1 - cos(2*pi*t/T))}
    mass: m_leg
    com: [0, 0, l/2]
    inertia: [m_leg*l^2/12, m_leg*l^2/12, 0]
  - name: trunk                  # held upright by the stance hip
    parent: stance_leg
    joint: {name: stance_hip, at: [0, 0, l], axis: [0, 1, 0], actuated: true,
            prescribed: -sag*alpha_m/4*(1 - cos(2*pi*t/T))}
    mass: m_b
    com: [0, -lat*w/2, h_b]
    inertia: [1.2, 0.9, 0.5]
  - name: swing_leg              # mirror of the stance leg: its foot slides on the ground
    parent: trunk
    joint: {name: swing_hip, at: [0, -lat*w, 0], axis: [0, 1, 0], actuated: true,
            prescribed: -sag*alpha_m/4*(1 - cos(2*pi*t/T))}
    mass: m_leg
    com: [0, 0, -l/2]
    inertia: [m_leg*l^2/12, m_leg*l^2/12, 0]
    points: {swing_foot: [0, 0, -l]}
  - name: lever_fork             # psi: the lever in the sagittal plane
    parent: trunk
    joint: {name: psi, at: [0, -lat*w/2, e], axis: [0, 1, 0], actuated: true}
  - name: lever                  # theta: the lever in the frontal plane
    parent: lever_fork
    joint: {name: theta, axis: [1, 0, 0], actuated: true}
    mass: m_c
    points: {mass_c: [0, 0, c]}
    com: [0, 0, c]

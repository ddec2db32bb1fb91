# The complete dynamic system of Vukobratovic & Frank, "On the stability of biped
# locomotion", Appendix II: a rigid body in six degrees of freedom (a `free` joint: x, y, z
# and the Z-Y-X Euler angles yaw, pitch, roll of the body frame; x forward, y left, z up)
# carried by two massless telescopic legs. A leg exists for the dynamics only while it
# supports: it joins its hip (a point of the body) to its foot (a point on the ground) and
# applies the paper's vector t = (T_alpha, T_beta, T_gamma, F_l) - the longitudinal, lateral
# and yaw torques on the body and the force along its length. Sinew derives the body's
# equations of motion M(q) qdd + h(q, qd) = Q; the leg wrench, the control laws 1-6 and the
# alternating support are in examples/vukobratovic/body6.cpp (docs/vukobratovic.md).
#
# Geometry, mass and every gain are ours (the paper gives none): a human-sized body of
# 60 kg with its hips 0.1 m below the centre of mass and 0.2 m apart, a nominal leg of
# l0 = 0.85 m (hip height), 0.6 m/s at the support switch (0.42 m/s mean).
model: vukobratovic_6dof_biped
planar: false
gravity: [0, 0, -g]
reference_q: [0, 0, z_d, 0, 0, 0]

parameters:
  g: 9.81
  m: {value: 60, unit: kg, doc: "the body (legs massless)"}
  i_xx: {value: 6, unit: kg m^2, doc: "roll moment of inertia about the centre of mass"}
  i_yy: {value: 5, unit: kg m^2, doc: "pitch moment of inertia"}
  i_zz: {value: 2, unit: kg m^2, doc: "yaw moment of inertia"}
  h_hip: {value: 0.1, unit: m, doc: "hip joints below the centre of mass (the paper's -z_H)"}
  w_hip: {value: 0.2, unit: m, doc: "distance between the hip joints (2 y_H)"}
  l0: {value: 0.85, unit: m, doc: "nominal leg length: hip height in the stationary gait"}
  z_d: {value: l0 + h_hip, unit: m, doc: "desired altitude of the centre of mass (z_ED)"}
  l_min: {value: 0.5, unit: m, doc: "shortest leg (a physical limit)"}
  l_max: {value: 1.2, unit: m, doc: "longest leg (a physical limit)"}
  v_d: {value: 0.6, unit: m/s, doc: "desired forward speed at the support switch (alpha = alpha_0)"}
  # control law 1, longitudinal torque T_alpha (pitch)
  c_alpha: {value: 600, unit: N m/rad}
  c_alpha_dot: {value: 110, unit: N m s/rad}
  # control law 2, lateral torque T_beta (roll)
  c_beta: {value: 2400, unit: N m/rad}
  c_beta_dot: {value: 170, unit: N m s/rad}
  # control law 3, yaw torque T_gamma
  c_gamma: {value: 200, unit: N m/rad}
  c_gamma_dot: {value: 40, unit: N m s/rad}
  # control law 4, leg force F_l (altitude), with the weight fed forward
  c_l: {value: 3000, unit: N/m}
  c_l_dot: {value: 600, unit: N s/m}
  # control laws 5-6, foot placement x_F = x_E + d_x + k_x (xdot_E - v_d), y_F = y_E +- d_y + k_y ydot_E
  d_x: {value: 0.15, unit: m, doc: "forward placement (the paper's d_x, for alpha_0)"}
  d_y: {value: 0.02, unit: m, doc: "lateral placement, + for leg 1 (left), - for leg 2"}
  k_x: {value: 0.2, unit: s, doc: "speed feedback of the placement (ours)"}
  k_y: {value: 0.3, unit: s, doc: "lateral-velocity feedback of the placement (ours)"}
  d_switch: {value: 0.15, unit: m, doc: "support passes to the other leg when x_E - x_F reaches it"}

bodies:
  - name: body
    parent: ground
    joint: {name: body, type: free}
    mass: m
    inertia: [i_xx, i_yy, i_zz]
    points: {hip_1: [0, w_hip/2, -h_hip], hip_2: [0, -w_hip/2, -h_hip]}

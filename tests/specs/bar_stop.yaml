# A uniform bar (1 kg, 0.5 m) on a revolute joint at the ground origin, q = 0 horizontal,
# with a range whose lower end -0.5 rad is a stop with restitution e: released horizontally
# it falls onto the stop, bounces with qd+ = -e qd- until it rests there, held. The same bar
# as the runtime's joint-stop tests (tests/unit/test_dynamics_joint_stops.cpp).
model: bar_stop
planar: true
parameters:
  l: {value: 0.5, unit: m}
  m: {value: 1, unit: kg}
  e: {value: 0.5, doc: "restitution of the stops"}
bodies:
  - name: bar
    parent: ground
    joint: {name: q1, range: [-0.5, 2], stops: {restitution: e}}
    mass: m
    com: [l/2, 0]
    inertia: m*l^2/12
